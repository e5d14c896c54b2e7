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
// visit them), so the result is unique: the same for any thread count and either way of filling it.
//   Blocked (host threads): the targets are cut into one contiguous block per thread; each block counts
//     its pairs per source, and then writes them at cursors that start after the earlier blocks'. No
//     atomics and no sort: locked instructions cost some 20 cycles each on a CPU, and the atomic fill
//     below took 1.4 ms per rebuild of a 10,000-stress-point collapse (bench/README.md).
//   Atomic (GPU threads): atomic counts and cursors, whose order depends on scheduling, then every
//     row sorted (as CellGrid sorts its cells).

#include <spsph/core/Types.hpp>
#include <spsph/kernels/CellGrid.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/RowOffsets.hpp>
#include <spsph/kernels/TargetBlocks.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <stdexcept>

namespace spsph {

enum class TransposeFill {
  Automatic,  // Blocked on host threads, Atomic elsewhere
  Blocked,
  Atomic,
};

namespace detail {

/// transpose_neighbour_list by atomic counts and cursors, then sorted rows.
template <class ExecSpace, class MemorySpace>
int transpose_by_atomics(const ExecSpace& exec, const NeighbourList<MemorySpace>& list, int sources,
                         const IndexField<MemorySpace>& offsets, const IndexField<MemorySpace>& entries,
                         const IndexField<MemorySpace>& slot) {
  IndexField<MemorySpace> cursor("spsph::transpose_cursor", sources);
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
  if (out_of_range > 0) return out_of_range;
  shifted_counts_to_offsets(exec, "spsph::transpose_offsets", offsets, sources);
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
      "spsph::transpose_sort_rows", Kokkos::RangePolicy<ExecSpace>(exec, 0, sources), KOKKOS_LAMBDA(const int j) {
        detail::sort_slice(entries, offsets(j), offsets(j + 1));
        for (int t = offsets(j); t < offsets(j + 1); ++t) slot(entries(t)) = t;
      });
  // 4. The entries become the targets of `list`: the sources of the transposed rows.
  Kokkos::parallel_for(
      "spsph::transpose_sources", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()),
      KOKKOS_LAMBDA(const int i) {
        for (int k = list.begin(i); k < list.end(i); ++k) entries(slot(k)) = i;
      });
  return 0;
}

/// transpose_neighbour_list by blocks of targets, each counted and filled by one thread in order.
template <class ExecSpace, class MemorySpace>
int transpose_by_blocks(const ExecSpace& exec, const NeighbourList<MemorySpace>& list, int sources,
                        const IndexField<MemorySpace>& offsets, const IndexField<MemorySpace>& entries,
                        const IndexField<MemorySpace>& slot) {
  const TargetBlocks split = target_blocks(exec, static_cast<std::int64_t>(list.num_targets()));
  const int blocks = split.count;
  // cursor(b, j): block b's pairs with source j, then where block b writes its next one in row j.
  Kokkos::View<int**, Kokkos::LayoutRight, MemorySpace> cursor("spsph::transpose_block_cursor", blocks, sources);
  int out_of_range = 0;
  Kokkos::parallel_reduce(
      "spsph::transpose_count_blocks", Kokkos::RangePolicy<ExecSpace>(exec, 0, blocks),
      KOKKOS_LAMBDA(const int b, int& bad) {
        for (int i = static_cast<int>(split.begin(b)); i < static_cast<int>(split.end(b)); ++i)
          for (int k = list.begin(i); k < list.end(i); ++k) {
            const int j = list.neighbour(k);
            if (j < 0 || j >= sources)
              ++bad;
            else
              ++cursor(b, j);
          }
      },
      out_of_range);
  if (out_of_range > 0) return out_of_range;
  // Row lengths (one slot to the right for the scan), and each block's start within its rows.
  Kokkos::parallel_for(
      "spsph::transpose_block_starts", Kokkos::RangePolicy<ExecSpace>(exec, 0, sources), KOKKOS_LAMBDA(const int j) {
        int running = 0;
        for (int b = 0; b < blocks; ++b) {
          const int count = cursor(b, j);
          cursor(b, j) = running;
          running += count;
        }
        offsets(j + 1) = running;
      });
  shifted_counts_to_offsets(exec, "spsph::transpose_offsets", offsets, sources);
  Kokkos::parallel_for(
      "spsph::transpose_fill_blocks", Kokkos::RangePolicy<ExecSpace>(exec, 0, blocks), KOKKOS_LAMBDA(const int b) {
        for (int i = static_cast<int>(split.begin(b)); i < static_cast<int>(split.end(b)); ++i)
          for (int k = list.begin(i); k < list.end(i); ++k) {
            const int j = list.neighbour(k);
            const int t = offsets(j) + cursor(b, j)++;
            entries(t) = i;
            slot(k) = t;
          }
      });
  return 0;
}

}  // namespace detail

/// `transposed` = the transpose of `list` (whose sources are indices in [0, num_sources)): row j
/// holds every target i of `list` that lists j, in ascending i; and slots(k) = the index in
/// `transposed` of pair k of `list`. Storage of `transposed` and `slots` is reused when large enough.
/// Both fills give the same result (TestTransposedPairs); `fill` picks one for a test.
template <class ExecSpace, class MemorySpace>
void transpose_neighbour_list(const ExecSpace& exec, const NeighbourList<MemorySpace>& list, std::size_t num_sources,
                              NeighbourList<MemorySpace>& transposed, IndexField<MemorySpace>& slots,
                              TransposeFill fill = TransposeFill::Automatic) {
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
  if (fill == TransposeFill::Automatic)
    fill = runs_on_host<ExecSpace>() ? TransposeFill::Blocked : TransposeFill::Atomic;
  const int sources = static_cast<int>(num_sources);
  const int out_of_range =
      fill == TransposeFill::Blocked
          ? detail::transpose_by_blocks(exec, list, sources, transposed.offsets, transposed.neighbours, slots)
          : detail::transpose_by_atomics(exec, list, sources, transposed.offsets, transposed.neighbours, slots);
  exec.fence();
  if (out_of_range > 0)
    throw std::invalid_argument("transpose_neighbour_list: the list has sources outside [0, num_sources)");
}

}  // namespace spsph
