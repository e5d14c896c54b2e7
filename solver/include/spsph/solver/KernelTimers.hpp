#pragma once
// Where a run's time goes, kernel by kernel (`spsph run --timers`): wall time of every named
// Kokkos parallel_for / reduce / scan, deep copy and fence, through Kokkos's profiling hooks, summed
// per name. The hooks are called on the launching thread around each kernel; the OpenMP and Serial
// backends run kernels synchronously, so each interval is the kernel's own time. (On CUDA a launch
// returns at once: the time lands on the next fence or deep copy. Set CUDA_LAUNCH_BLOCKING=1 for a
// per-kernel figure there.) One KernelTimers at a time; with none alive Kokkos runs without hooks.

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace spsph {

class KernelTimers {
 public:
  struct Entry {
    std::string name;  // the kernel's label, "deep_copy <dst> <- <src>" or "fence <label>"
    long calls = 0;
    double seconds = 0;
  };

  KernelTimers();  // installs the hooks; throws std::logic_error if another KernelTimers is alive
  KernelTimers(const KernelTimers&) = delete;
  KernelTimers& operator=(const KernelTimers&) = delete;
  ~KernelTimers();

  /// Removes the hooks (idempotent); the counts stay.
  void stop();
  /// Every name timed so far, the largest total first.
  std::vector<Entry> entries() const;
  /// Seconds since construction (or until stop()).
  double elapsed() const;
  /// A table of the `rows` largest entries against the elapsed wall time (the rest, and the time
  /// outside any kernel, in one line each), per step when steps > 0.
  void report(std::ostream& out, long steps, std::size_t rows = 25) const;
};

}  // namespace spsph
