#include <spsph/core/ParallelSettings.hpp>
#include <spsph/core/Types.hpp>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>

namespace spsph {

namespace {

/// Set in the re-executed process: OMP_WAIT_POLICY there is spsph's choice, not the user's.
constexpr const char* kDefaultedMarker = "SPSPH_DEFAULT_WAIT_POLICY";

/// libgomp's spin count before a waiting thread sleeps, when the user chose neither a policy nor a
/// count (bench/README, "Waiting threads"). A collapse step launches some 20 short kernels; a worker
/// that sleeps between them must be woken by a futex each time. Spinning briefly first bridges the
/// gaps: 300 spins took 12 % off a quiet 2-thread collapse run, and cost 6 % with the other core
/// busy (3000 spins: 13 % and about 50 %; libgomp's own 300000: 13 % and about 65 %).
constexpr const char* kDefaultSpinCount = "300";

bool set_in_environment(const char* name) {
  const char* value = std::getenv(name);
  return value && *value;
}

}  // namespace

void choose_default_wait_policy(char* argv[]) {
#if defined(KOKKOS_ENABLE_OPENMP) && !defined(SPSPH_BACKEND_SERIAL)  // a Serial build starts no threads
  if (set_in_environment("OMP_WAIT_POLICY")) return;
  const bool own_spin_count = !set_in_environment("GOMP_SPINCOUNT");  // the user's count is kept
  setenv("OMP_WAIT_POLICY", "passive", 1);
  if (own_spin_count) setenv("GOMP_SPINCOUNT", kDefaultSpinCount, 1);
  setenv(kDefaultedMarker, "1", 1);
  execv("/proc/self/exe", argv);
  // No re-execution (no /proc): go on with the runtime's own default, and say so.
  unsetenv("OMP_WAIT_POLICY");
  if (own_spin_count) unsetenv("GOMP_SPINCOUNT");
  unsetenv(kDefaultedMarker);
#else
  (void)argv;
#endif
}

ParallelSettings parallel_settings() {
  ParallelSettings s;
  s.backend = DefaultExecSpace::name();
  s.threads = static_cast<int>(DefaultExecSpace().concurrency());
#if defined(KOKKOS_ENABLE_OPENMP) && !defined(SPSPH_BACKEND_SERIAL)  // a Serial build starts no threads
  if (set_in_environment("GOMP_SPINCOUNT")) s.spin_count = std::getenv("GOMP_SPINCOUNT");
  if (const char* policy = std::getenv("OMP_WAIT_POLICY"); policy && *policy) {
    s.wait_policy = policy;
    std::transform(s.wait_policy.begin(), s.wait_policy.end(), s.wait_policy.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    s.wait_policy_source = std::getenv(kDefaultedMarker) ? "spsph default" : "OMP_WAIT_POLICY";
  } else {
    s.wait_policy = "runtime default";
    s.wait_policy_source = "OMP_WAIT_POLICY unset";
  }
#endif
  return s;
}

std::string parallel_description() {
  const ParallelSettings s = parallel_settings();
  std::string d = s.backend + ", " + std::to_string(s.threads) + (s.threads == 1 ? " thread" : " threads");
  if (s.wait_policy.empty()) return d;
  d += ", " + s.wait_policy + " waiting";
  if (!s.spin_count.empty()) d += " after " + s.spin_count + " spins";
  return d + " (" + s.wait_policy_source + ")";
}

}  // namespace spsph
