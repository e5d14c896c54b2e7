#pragma once
// Stress-point adaptation of the outside approach (thesis Section 6.0, algorithms (B) and (C)):
//   (B) boundary adaptation (Section 6.2.1, Figure 6.3): a node that interacts with dummy nodes
//       (a dummy within its kernel support) and moves faster than u_tol (0.4 m/s in every Chapter 6
//       run) has all its stress-points put on the node itself. The no-slip acts through the
//       stress-point - dummy pairs, so without this a configuration with few stress-points near
//       the wall (IIC) lets nodes through; the speed threshold keeps stationary regions (where it
//       would roughen the stress) untouched.
//   (C) isolated-node adaptation (Section 6.2.2): a node with at most two node-node
//       interactions (the self-pair not counted; Section 6.2.3's "< 2" contradicts Section 6.2.2's "<= 2", we use
//       <= 2) has its stress-points put on it: grad W(0) = 0, so a lone node then feels no stress
//       gradient instead of being flung by a single stress-point touching a dummy.
// The condition is re-evaluated every step; offsets return once it no longer holds (follow-node).

#include <spsph/core/Types.hpp>
#include <spsph/kernels/DummyWallTerms.hpp>
#include <spsph/kernels/NeighbourList.hpp>

namespace spsph {

struct StressPointAdaptation {
  bool boundary = false;      // (B)
  Real boundary_speed = 0.4;  // u_tol [m/s]
  bool isolated = false;      // (C)
  int max_interactions = 2;   // n_int <= this: isolated
};

/// Flags (1) the nodes whose stress-points collapse onto them; returns how many.
template <class ExecSpace, int Dim, class MemorySpace>
int flag_adapted_nodes(const ExecSpace& exec, const StressPointAdaptation& rule,
                       const NeighbourList<MemorySpace>& node_to_nodes,
                       const VectorField<Dim, MemorySpace>& node_position,
                       const nondeduced_t<VectorField<Dim, MemorySpace>>& node_velocity,
                       const DummyWallPairs<Dim, MemorySpace>& walls,
                       const nondeduced_t<VectorField<Dim, MemorySpace>>& dummy_position, Real support,
                       const FlagField<MemorySpace>& flags) {
  const Real support2 = support * support, speed2 = rule.boundary_speed * rule.boundary_speed;
  const bool boundary = rule.boundary && walls.active, isolated = rule.isolated;
  const int max_interactions = rule.max_interactions;
  int count = 0;
  Kokkos::parallel_reduce(
      "spsph::flag_adapted_nodes", Kokkos::RangePolicy<ExecSpace>(exec, 0, node_position.extent(0)),
      KOKKOS_LAMBDA(const int i, int& n) {
        bool adapt = false;
        if (isolated) {
          int interactions = 0;
          for (int k = node_to_nodes.begin(i); k < node_to_nodes.end(i); ++k) {
            const int j = node_to_nodes.neighbour(k);
            if (j == i) continue;
            Real r2 = 0;
            for (int d = 0; d < Dim; ++d) r2 += math::square(node_position(i, d) - node_position(j, d));
            if (r2 < support2) ++interactions;
          }
          adapt = interactions <= max_interactions;
        }
        if (!adapt && boundary) {
          Real u2 = 0;
          for (int d = 0; d < Dim; ++d) u2 += node_velocity(i, d) * node_velocity(i, d);
          if (u2 > speed2) {
            for (int k = walls.list.begin(i); k < walls.list.end(i) && !adapt; ++k) {
              const int b = walls.list.neighbour(k);
              Real r2 = 0;
              for (int d = 0; d < Dim; ++d) r2 += math::square(node_position(i, d) - dummy_position(b, d));
              adapt = r2 < support2;
            }
          }
        }
        flags(i) = adapt ? 1u : 0u;
        n += adapt ? 1 : 0;
      },
      count);
  return count;
}

/// Stress-points of flagged owner nodes go onto the node (offset 0 for this step).
template <class ExecSpace, int Dim, class MemorySpace>
void collapse_onto_flagged_owners(const ExecSpace& exec, const VectorField<Dim, MemorySpace>& sp_position,
                                  const nondeduced_t<VectorField<Dim, MemorySpace>>& node_position,
                                  const IndexField<MemorySpace>& owner, const FlagField<MemorySpace>& flags) {
  Kokkos::parallel_for(
      "spsph::collapse_stress_points", Kokkos::RangePolicy<ExecSpace>(exec, 0, sp_position.extent(0)),
      KOKKOS_LAMBDA(const int j) {
        const int i = owner(j);
        if (flags(i))
          for (int d = 0; d < Dim; ++d) sp_position(j, d) = node_position(i, d);
      });
}

}  // namespace spsph
