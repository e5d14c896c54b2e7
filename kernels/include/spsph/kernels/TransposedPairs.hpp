#pragma once
// The transpose of a neighbour list, and the slots of its pairs there. Stress-Particle SPH keeps two
// lists of the same pairs, node -> stress-points and stress-point -> nodes: r_ij = r_ji exactly in
// floating point ((a - b)^2 = (b - a)^2), so a pair within the radius is in both lists or in neither.
// Building the second as the transpose of the first costs no second grid search, and gives the slot
// map for free: per-pair data that is the same for both lists (W_ij) or changes sign
// (grad W_ij = -grad W_ji) can then be computed once and written into the other list's slot
// (refresh_transfer_pairs_both_ways, StressParticleStage.hpp).
//
// The transposed rows list their sources in ascending index (not in the order a cell grid would
// visit them). The fill scatters with atomic cursors, whose order depends on scheduling, so every
// row is then sorted (as CellGrid sorts its cells): the result is unique for any thread count.

#include <spsph/core/Types.hpp>
#include <spsph/kernels/CellGrid.hpp>
#include <spsph/kernels/NeighbourList.hpp>

#include <cstddef>
#include <stdexcept>

namespace spsph {

/// `transposed` = the transpose of `list` (whose sources are indices in [0, num_sources)): row j
/// holds every target i of `list` that lists j, in ascending i; and slots(k) = the index in
/// `transposed` of pair k of `list`. Storage of `transposed` and `slots` is reused when large enough.
template <class ExecSpace, class MemorySpace>
void transpose_neighbour_list(const ExecSpace& exec, const NeighbourList<MemorySpace>& list, std::size_t num_sources,
                              NeighbourList<MemorySpace>& transposed, IndexField<MemorySpace>& slots) {
  const std::size_t pairs = list.num_pairs();
  transposed.radius = list.radius;
  transposed.pairs = pairs;
  if (transposed.offsets.extent(0) != num_sources + 1)
    transposed.offsets = IndexField<MemorySpace>("spsph::NeighbourList::offsets", num_sources + 1);
  else
    Kokkos::deep_copy(exec, transposed.offsets, 0);
  if (transposed.capacity() < pairs) {
    transposed.neighbours = IndexField<MemorySpace>();
    transposed.neighbours = IndexField<MemorySpace>(
        Kokkos::view_alloc("spsph::NeighbourList::neighbours", Kokkos::WithoutInitializing), pairs + pairs / 4);
  }
  if (slots.extent(0) < pairs) {
    slots = IndexField<MemorySpace>();
    slots = IndexField<MemorySpace>(Kokkos::view_alloc("spsph::transposed_pair_slots", Kokkos::WithoutInitializing),
                                    pairs + pairs / 4);
  }
  IndexField<MemorySpace> cursor("spsph::transpose_cursor", num_sources);
  const auto offsets = transposed.offsets;
  const auto entries = transposed.neighbours;
  const auto slot = slots;
  const int sources = static_cast<int>(num_sources);
  int out_of_range = 0;
  // 1. Pairs per source, one slot to the right for the scan (atomic integer counts: exact).
  Kokkos::parallel_reduce(
      "spsph::transpose_count", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()),
      KOKKOS_LAMBDA(const int i, int& bad) {
        for (int k = list.begin(i); k < list.end(i); ++k) {
          const int j = list.neighbour(k);
          if (j < 0 || j >= sources)
            ++bad;
          else
            Kokkos::atomic_fetch_add(&offsets(j + 1), 1);
        }
      },
      out_of_range);
  if (out_of_range > 0)
    throw std::invalid_argument("transpose_neighbour_list: the list has sources outside [0, num_sources)");
  Kokkos::parallel_scan(
      "spsph::transpose_offsets", Kokkos::RangePolicy<ExecSpace>(exec, 1, num_sources + 1),
      KOKKOS_LAMBDA(const int c, int& running, const bool final) {
        running += offsets(c);
        if (final) offsets(c) = running;
      });
  // 2. Each pair's index k into its source's row (in scheduling order) ...
  Kokkos::parallel_for(
      "spsph::transpose_fill", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()), KOKKOS_LAMBDA(const int i) {
        for (int k = list.begin(i); k < list.end(i); ++k) {
          const int j = list.neighbour(k);
          entries(offsets(j) + Kokkos::atomic_fetch_add(&cursor(j), 1)) = k;
        }
      });
  // 3. ... sorted: ascending k is ascending target i, the rows of `list` being in target order. The
  // sorted position of k is its slot.
  Kokkos::parallel_for(
      "spsph::transpose_sort_rows", Kokkos::RangePolicy<ExecSpace>(exec, 0, num_sources), KOKKOS_LAMBDA(const int j) {
        detail::sort_slice(entries, offsets(j), offsets(j + 1));
        for (int t = offsets(j); t < offsets(j + 1); ++t) slot(entries(t)) = t;
      });
  // 4. The entries become the targets of `list`: the sources of the transposed rows.
  Kokkos::parallel_for(
      "spsph::transpose_sources", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()),
      KOKKOS_LAMBDA(const int i) {
        for (int k = list.begin(i); k < list.end(i); ++k) entries(slot(k)) = i;
      });
  exec.fence();
}

}  // namespace spsph
