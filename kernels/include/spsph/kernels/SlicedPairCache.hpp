#pragma once
// Per-step pair data of a neighbour list, laid out for a loop that advances `lanes` = 8
// consecutive targets together: one SIMD lane each on a CPU (StandardSphRatesLanes.hpp; with 4
// lanes, half a group per pass), or 8 adjacent threads on a GPU. Targets are taken in groups of 8 (group g: targets 8g
// .. 8g + 7); a group owns rows of 8 entries, and row r of group g holds the r-th pair of each of its 8 targets side by
// side (the sliced ELLPACK layout of sparse matrix codes, "SELL-8"). So the pair data of 8 targets is one contiguous
// load per component, not 8 scattered ones.
//
// Only the pairs with grad_i W_ij != 0 are kept, in the list's order: the self pair and the pairs
// inside the list's Verlet skin but beyond the kernel's support add nothing to any Standard SPH
// sum, and the loops over a PairKernelCache skip them one by one (a branch per entry that the
// stage loop can no longer afford once 8 targets share it). A target's sums therefore visit the
// same pairs in the same order as over the list itself, and give bitwise the same values.
//
// A group's rows run to the longest count of its targets; the shorter ones are padded with
// entries that are valid to read (neighbour 0, x_ij = grad W = 0) and that the loops mask out.
// Filled once per step (positions change once per step; the four RK4 stages read it).

#include <spsph/core/Types.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/RowOffsets.hpp>
#include <spsph/kernels/ShepardInterpolation.hpp>  // nondeduced_t

#include <cstddef>
#include <stdexcept>

namespace spsph {

template <int Dim, class MemorySpace>
struct SlicedPairCache {
  static constexpr int lanes = 8;
  IndexField<MemorySpace> group_offset;  // [groups + 1]: the first row of group g; the last, all rows
  IndexField<MemorySpace> group_rows;    // [groups]: rows in use this step (the longest count in g)
  IndexField<MemorySpace> count;         // [groups * lanes]: pairs kept for target i (0 past the end)
  IndexField<MemorySpace> neighbour;     // [rows * lanes]: j of entry (row, lane)
  Kokkos::View<Real* [Dim][lanes], Kokkos::LayoutRight, MemorySpace> xij;     // [row][d][lane]
  Kokkos::View<Real* [Dim][lanes], Kokkos::LayoutRight, MemorySpace> grad_w;  // [row][d][lane]
  // W_ij `with_values`, else empty: of every list entry in the list's own order (XSPH's move reads
  // it, PositionUpdate.hpp), and of every kept pair as x_ij (the artificial stress's f_ij, Eq. (4.83)).
  Kokkos::View<Real*, MemorySpace> w;
  Kokkos::View<Real* [lanes], Kokkos::LayoutRight, MemorySpace> w_pair;  // [row][lane]
  std::size_t targets = 0;                                               // the list's targets at the last fill

  std::size_t num_groups() const { return (targets + lanes - 1) / lanes; }
  /// Rows the storage can hold before update_sliced_pair_cache must reallocate.
  std::size_t capacity_rows() const { return xij.extent(0); }

  /// Target i's entries: e = (first row + r) * lanes + lane for r = 0 .. count(i) - 1.
  KOKKOS_INLINE_FUNCTION int first_entry(int i) const { return group_offset(i / lanes) * lanes + i % lanes; }
  KOKKOS_INLINE_FUNCTION int end_entry(int i) const { return first_entry(i) + count(i) * lanes; }
};

/// Fills `cache` for `list` (node -> node, or any targets -> sources) from the current positions:
/// x_ij = x_i - x_j and grad_i W_ij of every pair with grad W != 0, and, `with_values`, W_ij of
/// every list entry in the list's own order and of every kept pair (SlicedPairCache::w, w_pair). Reallocates
/// with 25 % headroom when the rows outgrow the storage. The same cache for any thread count.
template <class ExecSpace, int Dim, class MemorySpace, class Kernel>
void update_sliced_pair_cache(const ExecSpace& exec, const NeighbourList<MemorySpace>& list,
                              const VectorField<Dim, MemorySpace>& target_position,
                              const nondeduced_t<VectorField<Dim, MemorySpace>>& source_position, const Kernel& kernel,
                              SlicedPairCache<Dim, MemorySpace>& cache, bool with_values = false) {
  using Cache = SlicedPairCache<Dim, MemorySpace>;
  constexpr int L = Cache::lanes;
  const int n = static_cast<int>(list.num_targets());
  if (target_position.extent(0) != list.num_targets())
    throw std::invalid_argument(
        "update_sliced_pair_cache: the target positions and the list's targets differ in number");
  cache.targets = list.num_targets();
  const int groups = static_cast<int>(cache.num_groups());
  if (cache.group_offset.extent(0) != static_cast<std::size_t>(groups) + 1) {
    cache.group_offset = IndexField<MemorySpace>("spsph::SlicedPairCache::group_offset", groups + 1);
    cache.group_rows = IndexField<MemorySpace>("spsph::SlicedPairCache::group_rows", groups);
    cache.count = IndexField<MemorySpace>("spsph::SlicedPairCache::count", groups * L);
  }
  // Each group's rows: its longest list row, an upper bound on the pairs kept this step. Stored one
  // slot to the right, then scanned into offsets (RowOffsets.hpp).
  const auto group_offset = cache.group_offset;
  Kokkos::parallel_for(
      "spsph::sliced_pair_rows", Kokkos::RangePolicy<ExecSpace>(exec, 0, groups), KOKKOS_LAMBDA(const int g) {
        int longest = 0;
        for (int l = 0; l < L && g * L + l < n; ++l) {
          const int c = list.count(g * L + l);
          longest = c > longest ? c : longest;
        }
        group_offset(g + 1) = longest;
      });
  const std::size_t rows = groups == 0 ? 0
                                       : static_cast<std::size_t>(shifted_counts_to_offsets(
                                             exec, "spsph::sliced_pair_offsets", group_offset, groups));
  if (cache.capacity_rows() < rows) {
    const std::size_t grown = cache.capacity_rows() == 0 ? rows : rows + rows / 4;
    cache.neighbour = IndexField<MemorySpace>(
        Kokkos::view_alloc("spsph::SlicedPairCache::neighbour", Kokkos::WithoutInitializing), grown * L);
    cache.xij =
        decltype(cache.xij)(Kokkos::view_alloc("spsph::SlicedPairCache::xij", Kokkos::WithoutInitializing), grown);
    cache.grad_w = decltype(cache.grad_w)(
        Kokkos::view_alloc("spsph::SlicedPairCache::grad_w", Kokkos::WithoutInitializing), grown);
  }
  if (!with_values) {
    cache.w = {};
    cache.w_pair = {};
  } else {
    if (cache.w.extent(0) < list.capacity())
      cache.w = decltype(cache.w)(Kokkos::view_alloc("spsph::SlicedPairCache::w", Kokkos::WithoutInitializing),
                                  list.capacity());
    if (cache.w_pair.extent(0) < cache.capacity_rows())
      cache.w_pair = decltype(cache.w_pair)(
          Kokkos::view_alloc("spsph::SlicedPairCache::w_pair", Kokkos::WithoutInitializing), cache.capacity_rows());
  }
  const auto group_rows = cache.group_rows;
  const auto count = cache.count;
  const auto neighbour = cache.neighbour;
  const auto xij = cache.xij;
  const auto grad_w = cache.grad_w;
  const auto w = cache.w;
  const auto w_pair = cache.w_pair;
  Kokkos::parallel_for(
      "spsph::sliced_pair_cache", Kokkos::RangePolicy<ExecSpace>(exec, 0, groups), KOKKOS_LAMBDA(const int g) {
        const int first_row = group_offset(g);
        int used = 0;
        for (int l = 0; l < L; ++l) {
          const int i = g * L + l;
          int kept = 0;
          if (i < n)
            for (int k = list.begin(i); k < list.end(i); ++k) {
              const int j = list.neighbour(k);
              const auto pair = pair_geometry<Dim>(target_position, i, source_position, j);
              const auto dw = kernel.gradient(pair.xij, pair.r);
              const Real w_ij = with_values ? kernel.value(pair.r) : Real(0);
              if (with_values) w(k) = w_ij;
              bool inside = false;
              for (int d = 0; d < Dim; ++d) inside = inside || dw[d] != 0;
              if (!inside) continue;
              const int row = first_row + kept++;
              if (with_values) w_pair(row, l) = w_ij;
              neighbour(row * L + l) = j;
              for (int d = 0; d < Dim; ++d) {
                xij(row, d, l) = pair.xij[d];
                grad_w(row, d, l) = dw[d];
              }
            }
          count(i) = kept;
          used = kept > used ? kept : used;
        }
        for (int l = 0; l < L; ++l)  // padding up to the group's longest: valid to read, masked by the loops
          for (int row = first_row + count(g * L + l); row < first_row + used; ++row) {
            neighbour(row * L + l) = 0;
            for (int d = 0; d < Dim; ++d) xij(row, d, l) = grad_w(row, d, l) = 0;
            if (with_values) w_pair(row, l) = 0;
          }
        group_rows(g) = used;
      });
}

/// The same fill under the name of PairKernelCache's (PairKernelCache.hpp), so that a phase can
/// choose its cache's layout by type alone (StandardSphPhase's PairCache).
template <class ExecSpace, int Dim, class MemorySpace, class Kernel>
void update_pair_kernel_cache(const ExecSpace& exec, const NeighbourList<MemorySpace>& list,
                              const VectorField<Dim, MemorySpace>& target_position,
                              const nondeduced_t<VectorField<Dim, MemorySpace>>& source_position, const Kernel& kernel,
                              SlicedPairCache<Dim, MemorySpace>& cache, bool with_values = false) {
  update_sliced_pair_cache(exec, list, target_position, source_position, kernel, cache, with_values);
}

}  // namespace spsph
