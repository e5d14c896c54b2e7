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

}  // namespace

void choose_default_wait_policy(char* argv[]) {
#if defined(KOKKOS_ENABLE_OPENMP) && !defined(SPSPH_BACKEND_SERIAL)  // a Serial build starts no threads
  if (const char* policy = std::getenv("OMP_WAIT_POLICY"); policy && *policy) return;
  setenv("OMP_WAIT_POLICY", "passive", 1);
  setenv(kDefaultedMarker, "1", 1);
  execv("/proc/self/exe", argv);
  // No re-execution (no /proc): go on with the runtime's own default, and say so.
  unsetenv("OMP_WAIT_POLICY");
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
  if (!s.wait_policy.empty()) d += ", " + s.wait_policy + " waiting (" + s.wait_policy_source + ")";
  return d;
}

}  // namespace spsph
