#pragma once
// Nodes without stress-point neighbours (inside approach, thesis Section 5.5.1, Figure 5.20): once the flow pulls a
// node away from every stress-point, nothing acts on it but gravity, and it travels on alone. The thesis's remedy, kept
// for all its later inside-approach runs, assigns such isolated nodes zero velocity. A node is isolated when its
// transfer weights from the stress-points sum to zero (no stress-point with W > 0 within the support).

#include <spsph/core/Types.hpp>
#include <spsph/kernels/InterpolationWeights.hpp>
#include <spsph/kernels/NeighbourList.hpp>

namespace spsph {

/// flag(i) = 1 where node i has no stress-point neighbour; returns how many such nodes there are.
template <class ExecSpace, class MemorySpace>
int flag_nodes_without_stress_points(const ExecSpace& exec, const NeighbourList<MemorySpace>& to_points,
                                     const InterpolationWeights<MemorySpace>& phi,
                                     const FlagField<MemorySpace>& isolated) {
  int count = 0;
  Kokkos::parallel_reduce(
      "spsph::flag_isolated_nodes", Kokkos::RangePolicy<ExecSpace>(exec, 0, to_points.num_targets()),
      KOKKOS_LAMBDA(const int i, int& n) {
        Real sum = 0;
        for (int k = to_points.begin(i); k < to_points.end(i); ++k) sum += math::abs(phi(k));
        isolated(i) = sum > 0 ? 0u : 1u;
        n += sum > 0 ? 0 : 1;
      },
      count);
  return count;
}

/// u_i = 0 if node i is flagged (per node, inside a phase's stage update).
template <int Dim, class MemorySpace>
KOKKOS_INLINE_FUNCTION void zero_velocity_if_isolated(const FlagField<MemorySpace>& isolated,
                                                      const VectorField<Dim, MemorySpace>& velocity, int i) {
  if (isolated(i))
    for (int d = 0; d < Dim; ++d) velocity(i, d) = 0;
}

}  // namespace spsph
