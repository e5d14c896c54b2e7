#pragma once
// Per-pair kernel data of a neighbour list: x_ij and grad_i W_ij for every pair k, in list order.
// Positions change once per step and every RK4 stage sums over the same pairs, so a phase fills
// this once per step and its four stage loops stream it instead of re-gathering positions and
// re-evaluating the kernel (a square root, a branch and a division per pair). On request it also
// keeps W_ij itself, which XSPH's position update reads at the same positions (PositionUpdate.hpp).

#include <spsph/core/Types.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/ShepardInterpolation.hpp>

namespace spsph {

template <int Dim, class MemorySpace>
struct PairKernelCache {
  // LayoutRight: a pair's components are adjacent, and a target's pairs are contiguous.
  Kokkos::View<Real* [Dim], Kokkos::LayoutRight, MemorySpace> xij;
  Kokkos::View<Real* [Dim], Kokkos::LayoutRight, MemorySpace> grad_w;
  Kokkos::View<Real*, MemorySpace> w;  // W_ij; empty unless filled `with_values`

  std::size_t size() const { return xij.extent(0); }
};

/// Fills `cache` for `list` (reallocating when the list has grown); W_ij too when `with_values`
/// (else `cache.w` is emptied, so that no stale value is ever read).
template <class ExecSpace, int Dim, class MemorySpace, class Kernel>
void update_pair_kernel_cache(const ExecSpace& exec, const NeighbourList<MemorySpace>& list,
                              const VectorField<Dim, MemorySpace>& target_position,
                              const nondeduced_t<VectorField<Dim, MemorySpace>>& source_position, const Kernel& kernel,
                              PairKernelCache<Dim, MemorySpace>& cache, bool with_values = false) {
  if (cache.xij.extent(0) < list.capacity()) {
    cache.xij = decltype(cache.xij)(Kokkos::view_alloc("spsph::PairKernelCache::xij", Kokkos::WithoutInitializing),
                                    list.capacity());
    cache.grad_w = decltype(cache.grad_w)(
        Kokkos::view_alloc("spsph::PairKernelCache::grad_w", Kokkos::WithoutInitializing), list.capacity());
  }
  if (!with_values)
    cache.w = {};
  else if (cache.w.extent(0) < list.capacity())
    cache.w = decltype(cache.w)(Kokkos::view_alloc("spsph::PairKernelCache::w", Kokkos::WithoutInitializing),
                                list.capacity());
  const auto xij = cache.xij;
  const auto grad_w = cache.grad_w;
  const auto w = cache.w;
  Kokkos::parallel_for(
      "spsph::pair_kernel_cache", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()),
      KOKKOS_LAMBDA(const int i) {
        for (int k = list.begin(i); k < list.end(i); ++k) {
          const auto pair = pair_geometry<Dim>(target_position, i, source_position, list.neighbour(k));
          const auto dw = kernel.gradient(pair.xij, pair.r);
          for (int d = 0; d < Dim; ++d) {
            xij(k, d) = pair.xij[d];
            grad_w(k, d) = dw[d];
          }
          if (with_values) w(k) = kernel.value(pair.r);
        }
      });
}

}  // namespace spsph
