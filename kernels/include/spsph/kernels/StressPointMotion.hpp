#pragma once
// Stress-point position updates of Stress-Particle SPH (thesis Section 6.0):
//   (A) follow-the-node: x_sp = x_owner + d_sp with the constant offset d_sp of the configuration;
//   (D) interpolated velocity: x_sp += dt (u_sp^n + u_sp^{n+1}) / 2, Eq. (4.113) with the velocity
//       interpolated from the nodes.

#include <spsph/core/Types.hpp>
#include <spsph/kernels/ShepardInterpolation.hpp>

namespace spsph {

/// d_sp = x_sp - x_owner for every (owned) stress-point.
template <class ExecSpace, int Dim, class MemorySpace>
void stress_point_offsets(const ExecSpace& exec, const VectorField<Dim, MemorySpace>& sp_position,
                          const nondeduced_t<VectorField<Dim, MemorySpace>>& node_position,
                          const IndexField<MemorySpace>& owner,
                          const nondeduced_t<VectorField<Dim, MemorySpace>>& offset) {
  Kokkos::parallel_for(
      "spsph::stress_point_offsets", Kokkos::RangePolicy<ExecSpace>(exec, 0, sp_position.extent(0)),
      KOKKOS_LAMBDA(const int j) {
        for (int d = 0; d < Dim; ++d) offset(j, d) = sp_position(j, d) - node_position(owner(j), d);
      });
}

/// (A): x_sp = x_owner + d_sp.
template <class ExecSpace, int Dim, class MemorySpace>
void follow_owner_nodes(const ExecSpace& exec, const VectorField<Dim, MemorySpace>& sp_position,
                        const nondeduced_t<VectorField<Dim, MemorySpace>>& node_position,
                        const IndexField<MemorySpace>& owner,
                        const nondeduced_t<VectorField<Dim, MemorySpace>>& offset) {
  Kokkos::parallel_for(
      "spsph::follow_the_node", Kokkos::RangePolicy<ExecSpace>(exec, 0, sp_position.extent(0)),
      KOKKOS_LAMBDA(const int j) {
        for (int d = 0; d < Dim; ++d) sp_position(j, d) = node_position(owner(j), d) + offset(j, d);
      });
}

/// (D): x += dt (u_old + u_new) / 2.
template <class ExecSpace, int Dim, class MemorySpace>
void advance_with_mean_velocity(const ExecSpace& exec, const VectorField<Dim, MemorySpace>& position,
                                const nondeduced_t<VectorField<Dim, MemorySpace>>& velocity_old,
                                const nondeduced_t<VectorField<Dim, MemorySpace>>& velocity_new, Real dt) {
  Kokkos::parallel_for(
      "spsph::advance_stress_points", Kokkos::RangePolicy<ExecSpace>(exec, 0, position.extent(0)),
      KOKKOS_LAMBDA(const int j) {
        for (int d = 0; d < Dim; ++d) position(j, d) += Real(0.5) * dt * (velocity_old(j, d) + velocity_new(j, d));
      });
}

}  // namespace spsph
