#pragma once
// Where a run's time goes, kernel by kernel (`spsph run --timers`): wall time of every named
// Kokkos parallel_for / reduce / scan, deep copy and fence, through Kokkos's profiling hooks, summed
// per name. The hooks are called on the launching thread around each kernel. While hooks are set,
// Kokkos (3.4 and later, by its default tool settings) fences before each kernel's begin and end
// hooks, so on CUDA too an interval is the kernel's run time (at the price of a fence per launch);
// on OpenMP and Serial kernels are synchronous anyway. Fences inside a kernel's or a deep copy's
// interval are not counted twice. One KernelTimers at a time; with none alive Kokkos runs without
// hooks.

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
