#pragma once
// Where a stage's pair loop takes the geometry of list entry k = (i, j): x_ij = x_i - x_j, r_ij^2
// and grad_i W_ij (Eq. (4.16)). Two sources, giving bitwise the same values (both are
// pair_geometry followed by Kernel::gradient):
//
//   CachedPairGradients  reads a PairKernelCache filled once per step: 32 bytes per list entry in
//                        2D, streamed by each of the four stages, plus the refresh's pass.
//   KernelPairGradients  evaluates them in place from the positions and the kernel: no per-pair
//                        storage, a square root and a division per pair and stage instead.
//
//   SlicedPairGradients  reads a SlicedPairCache (SlicedPairCache.hpp): the same values for the
//                        pairs with grad W != 0 only, 8 targets' pairs side by side, for the
//                        loop over 8 or 4 targets at a time (StandardSphRatesLanes.hpp).
//
// Which is faster depends on the machine's memory bandwidth against its arithmetic (bench/README:
// "Pair gradients in place"); on a GPU the in-place form also holds far fewer bytes per node.
// `load` returns false for an entry whose gradient is zero (j = i, or beyond the support inside
// the list's Verlet skin): every pair term is then zero and the loop skips it.

#include <spsph/core/Types.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/PairKernelCache.hpp>
#include <spsph/kernels/SlicedPairCache.hpp>

namespace spsph {

/// The entries of one target in a pair source: k = first, first + step, ... < last.
struct PairEntries {
  int first, last, step;
};

template <int Dim, class MemorySpace>
struct CachedPairGradients {
  PairKernelCache<Dim, MemorySpace> cache;

  /// The cache matches `list` (it was filled for it this step).
  bool matches(const NeighbourList<MemorySpace>& list) const { return cache.size() >= list.num_pairs(); }

  KOKKOS_INLINE_FUNCTION PairEntries entries(const NeighbourList<MemorySpace>& list, int i) const {
    return {list.begin(i), list.end(i), 1};
  }

  /// Entry k of target i: j, x_ij, r_ij^2 and grad_i W_ij; false (j unread) when grad W is zero.
  KOKKOS_INLINE_FUNCTION bool load(const NeighbourList<MemorySpace>& list, int /*i*/, int k, int& j, Vec<Dim>& xij,
                                   Real& r2, Vec<Dim>& dw) const {
    bool inside = false;
    for (int d = 0; d < Dim; ++d) {
      dw[d] = cache.grad_w(k, d);
      inside = inside || dw[d] != 0;
    }
    if (!inside) return false;  // decided before the neighbour's index is even read
    j = list.neighbour(k);
    r2 = 0;
    for (int d = 0; d < Dim; ++d) {
      xij[d] = cache.xij(k, d);
      r2 += xij[d] * xij[d];
    }
    return true;
  }
};

template <int Dim, class MemorySpace, class Kernel>
struct KernelPairGradients {
  VectorField<Dim, MemorySpace> target_position, source_position;
  Kernel kernel;
  /// r^2 beyond which grad W is exactly zero: the support with a margin of 1e-6, so that the test
  /// cannot skip a pair Kernel::gradient would give a (rounded) non-zero value.
  Real zero_beyond2 = 0;

  KernelPairGradients() = default;
  KernelPairGradients(const VectorField<Dim, MemorySpace>& targets, const VectorField<Dim, MemorySpace>& sources,
                      const Kernel& w)
      : target_position(targets), source_position(sources), kernel(w) {
    const Real r = w.support_radius() * (1 + Real(1e-6));
    zero_beyond2 = r * r;
  }

  bool matches(const NeighbourList<MemorySpace>&) const { return true; }

  KOKKOS_INLINE_FUNCTION PairEntries entries(const NeighbourList<MemorySpace>& list, int i) const {
    return {list.begin(i), list.end(i), 1};
  }

  KOKKOS_INLINE_FUNCTION bool load(const NeighbourList<MemorySpace>& list, int i, int k, int& j, Vec<Dim>& xij,
                                   Real& r2, Vec<Dim>& dw) const {
    j = list.neighbour(k);
    r2 = 0;
    for (int d = 0; d < Dim; ++d) {  // as pair_geometry
      xij[d] = target_position(i, d) - source_position(j, d);
      r2 += xij[d] * xij[d];
    }
    if (r2 > zero_beyond2) return false;
    dw = kernel.gradient(xij, math::sqrt(r2));
    bool inside = false;
    for (int d = 0; d < Dim; ++d) inside = inside || dw[d] != 0;
    return inside;
  }
};

/// Reads a SlicedPairCache filled this step: only pairs with grad W != 0 are in it, in the list's
/// order, so `load` is never false; target i's entries are `lanes` apart.
template <int Dim, class MemorySpace>
struct SlicedPairGradients {
  SlicedPairCache<Dim, MemorySpace> cache;

  bool matches(const NeighbourList<MemorySpace>& list) const {
    return cache.targets == list.num_targets() && cache.group_rows.extent(0) == cache.num_groups();
  }

  KOKKOS_INLINE_FUNCTION PairEntries entries(const NeighbourList<MemorySpace>&, int i) const {
    const int first = cache.first_entry(i);
    return {first, first + cache.count(i) * SlicedPairCache<Dim, MemorySpace>::lanes,
            SlicedPairCache<Dim, MemorySpace>::lanes};
  }

  KOKKOS_INLINE_FUNCTION bool load(const NeighbourList<MemorySpace>&, int /*i*/, int e, int& j, Vec<Dim>& xij, Real& r2,
                                   Vec<Dim>& dw) const {
    constexpr int L = SlicedPairCache<Dim, MemorySpace>::lanes;
    const int row = e / L, lane = e % L;
    j = cache.neighbour(e);
    r2 = 0;
    for (int d = 0; d < Dim; ++d) {
      dw[d] = cache.grad_w(row, d, lane);
      xij[d] = cache.xij(row, d, lane);
      r2 += xij[d] * xij[d];
    }
    return true;
  }
};

/// A pair loop's source of pair gradients: a PairKernelCache is read as CachedPairGradients, a
/// SlicedPairCache as SlicedPairGradients, any other source is used as it is.
template <int Dim, class MemorySpace>
CachedPairGradients<Dim, MemorySpace> pair_gradients(const PairKernelCache<Dim, MemorySpace>& cache) {
  return {cache};
}
template <int Dim, class MemorySpace>
SlicedPairGradients<Dim, MemorySpace> pair_gradients(const SlicedPairCache<Dim, MemorySpace>& cache) {
  return {cache};
}
template <class Pairs>
const Pairs& pair_gradients(const Pairs& pairs) {
  return pairs;
}

}  // namespace spsph
