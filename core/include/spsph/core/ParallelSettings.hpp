#pragma once
// How spsph runs in parallel: the backend, its thread count and the OpenMP wait policy. With one
// core busy elsewhere, OpenMP threads that spin between parallel regions (libgomp's default)
// slowed a 2-thread run down 20x, so spsph waits passively unless OMP_WAIT_POLICY says otherwise:
// after a short spin (GOMP_SPINCOUNT = 300, unless the user set a count), which bridges the short
// gaps between a step's kernels without a futex wake-up each time. Printed by `spsph info` and in
// a run's start line.

#include <string>

namespace spsph {

/// First thing in main, before Kokkos or any OpenMP region: sets OMP_WAIT_POLICY=passive (and
/// GOMP_SPINCOUNT=300 unless set) when the user has not set a policy, and re-executes the program so the OpenMP runtime
/// (which reads its environment when it is loaded, before main) sees it. Returns only in the process that goes on.
void choose_default_wait_policy(char* argv[]);

struct ParallelSettings {
  std::string backend;  // spsph's execution space, e.g. "OpenMP"
  int threads = 1;      // its concurrency (host threads; on a GPU, the device's)
  /// OpenMP threads' wait policy, lower case ("passive", "active"); empty without OpenMP.
  std::string wait_policy;
  std::string wait_policy_source;  // "spsph default" or "OMP_WAIT_POLICY" (the user's environment)
  std::string spin_count;          // GOMP_SPINCOUNT, empty when unset (the runtime's default)
};

/// The settings in effect (Kokkos must be initialised).
ParallelSettings parallel_settings();

/// One phrase for a run's start line: "OpenMP, 2 threads, passive waiting after 300 spins (spsph
/// default)".
std::string parallel_description();

}  // namespace spsph
