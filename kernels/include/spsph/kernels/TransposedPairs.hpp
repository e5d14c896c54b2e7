#pragma once
// The slots of one list's pairs in its transposed list. Stress-Particle SPH keeps two lists of the
// same pairs, node -> stress-points and stress-point -> nodes (built with the same radius from the
// same positions: r_ij = r_ji, so the pair is in both or in neither). Per-pair data that is the same
// for both (W_ij) or changes sign (grad W_ij = -grad W_ji) can then be computed once, over one list,
// and written into the other list's slot (refresh_transfer_pairs_both_ways, StressParticleStage.hpp).
// Each slot of the transposed list receives exactly one pair, so the write needs no atomics and
// the result does not depend on the thread count.

#include <spsph/core/Types.hpp>
#include <spsph/kernels/NeighbourList.hpp>

namespace spsph {

/// slots(k) = the index in `transposed` of pair k of `list` (target i, source j): the entry of
/// target j whose source is i. Returns false, leaving `slots` unusable, when the lists are not
/// transposes of each other (a pair missing from either, or pair counts that differ). `slots` is
/// reallocated only when it is too small.
template <class ExecSpace, class MemorySpace>
bool transpose_pair_slots(const ExecSpace& exec, const NeighbourList<MemorySpace>& list,
                          const NeighbourList<MemorySpace>& transposed, IndexField<MemorySpace>& slots) {
  if (list.num_pairs() != transposed.num_pairs()) return false;
  if (slots.extent(0) < list.num_pairs())
    slots = IndexField<MemorySpace>(Kokkos::view_alloc("spsph::transposed_pair_slots", Kokkos::WithoutInitializing),
                                    list.num_pairs());
  const auto out = slots;
  const int sources = static_cast<int>(transposed.num_targets());
  int missing = 0;
  Kokkos::parallel_reduce(
      "spsph::transpose_pair_slots", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()),
      KOKKOS_LAMBDA(const int i, int& lost) {
        for (int k = list.begin(i); k < list.end(i); ++k) {
          const int j = list.neighbour(k);
          int slot = -1;
          if (j >= 0 && j < sources)
            for (int t = transposed.begin(j); t < transposed.end(j); ++t)
              if (transposed.neighbour(t) == i) {
                slot = t;
                break;
              }
          out(k) = slot;
          if (slot < 0) ++lost;
        }
      },
      missing);
  // Equal pair counts and every pair found: the map is one-to-one, since a target lists a source
  // at most once.
  return missing == 0;
}

}  // namespace spsph
