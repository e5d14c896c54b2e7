#pragma once
// What the step benchmarks share: the node counts they run at, and the memory a solver holds.
//
// Node counts: 1e4, 1e5, 1e6; with SPSPH_BENCH_LARGE=1 in the environment also 1e7 (for a GPU:
// ci/device-check.sh sets it; on two CPU cores a 1e7 step takes seconds and gigabytes).
//
// Memory: DeviceMemoryMeter counts, through Kokkos's profiling hooks for allocations, the bytes
// allocated in the default memory space while it is alive, and their peak: Views a solver
// allocates (nodes, lists, pair caches, RK4 buffers, scratch), not the host copies of the set-up.
// Counting only happens at allocation and deallocation; the meter is removed before the timed loop.

#include <spsph/core/Types.hpp>

#include <benchmark/benchmark.h>

#include <Kokkos_Core.hpp>
#include <cstdint>
#include <cstdlib>
#include <cstring>

namespace spsph::bench {

/// SPSPH_BENCH_LARGE is set (and not "0"): also 1e7 nodes.
inline bool large_sizes() {
  const char* large = std::getenv("SPSPH_BENCH_LARGE");
  return large && std::strcmp(large, "0") != 0;
}

inline void node_counts(benchmark::internal::Benchmark* b) {
  for (std::int64_t n : {10000, 100000, 1000000}) b->Arg(n);
  if (large_sizes()) b->Arg(10000000);
}

/// Live and peak bytes allocated in DefaultExecSpace's memory space while the meter exists (one
/// meter at a time).
class DeviceMemoryMeter {
 public:
  DeviceMemoryMeter() {
    state() = {};
    Kokkos::Tools::Experimental::set_allocate_data_callback(&on_allocate);
    Kokkos::Tools::Experimental::set_deallocate_data_callback(&on_deallocate);
  }
  DeviceMemoryMeter(const DeviceMemoryMeter&) = delete;
  DeviceMemoryMeter& operator=(const DeviceMemoryMeter&) = delete;
  ~DeviceMemoryMeter() { stop(); }

  /// Removes the hooks (idempotent): what follows runs without profiling callbacks.
  void stop() {
    Kokkos::Tools::Experimental::set_allocate_data_callback(nullptr);
    Kokkos::Tools::Experimental::set_deallocate_data_callback(nullptr);
  }
  std::int64_t peak_bytes() const { return state().peak; }

 private:
  struct State {
    std::int64_t live = 0, peak = 0;
  };
  static State& state() {
    static State s;
    return s;
  }
  static bool counted(const Kokkos_Profiling_SpaceHandle& space) {
    return std::strcmp(space.name, DefaultExecSpace::memory_space::name()) == 0;
  }
  static void on_allocate(const Kokkos_Profiling_SpaceHandle space, const char*, const void*, const uint64_t size) {
    if (!counted(space)) return;
    auto& s = state();
    s.live += static_cast<std::int64_t>(size);
    if (s.live > s.peak) s.peak = s.live;
  }
  static void on_deallocate(const Kokkos_Profiling_SpaceHandle space, const char*, const void*, const uint64_t size) {
    if (counted(space)) state().live -= static_cast<std::int64_t>(size);
  }
};

/// bytes_per_node: the meter's peak over `nodes` (set-up and the first step included).
inline void report_memory(benchmark::State& state, const DeviceMemoryMeter& meter, double nodes) {
  state.counters["bytes_per_node"] = static_cast<double>(meter.peak_bytes()) / nodes;
}

}  // namespace spsph::bench
