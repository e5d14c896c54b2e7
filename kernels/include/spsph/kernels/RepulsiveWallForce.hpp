#pragma once
// Soft repulsive boundary force (Liu, Shao & Chang 2012; thesis Section 4.4, Eqs. (4.65)-(4.69), Figure 4.6b):
// boundary particles on the wall surface, dx/2 apart, push every node within 1.5 dx away:
//
//   F_i = sum_j 0.01 c^2 chi(r) f(gamma) x_ij / r^2,   chi = 1 - r / (1.5 dx) (r < 1.5 dx),
//   gamma = r / (0.75 h),  f = 2/3 (gamma <= 2/3); 2 gamma - 1.5 gamma^2 (<= 1); 0.5 (2 - gamma)^2 (< 2)
//
// an acceleration [m/s^2] added to the node momentum (4.65); c is the numerical sound speed. The
// boundary particles take no part in any gradient. Optional (case key wall.repulsive_force): the
// thesis needs it for the inside approach (Sections 4.8.6, 5.5) and drops it in Chapter 6 (Section 6.2).

#include <spsph/core/Math.hpp>
#include <spsph/core/Types.hpp>
#include <spsph/kernels/NeighbourList.hpp>

namespace spsph {

/// f(gamma) of Eq. (4.69).
KOKKOS_INLINE_FUNCTION Real repulsive_force_shape(Real gamma) {
  if (gamma <= Real(2) / 3) return Real(2) / 3;
  if (gamma <= 1) return 2 * gamma - Real(1.5) * gamma * gamma;
  if (gamma < 2) return Real(0.5) * (2 - gamma) * (2 - gamma);
  return 0;
}

/// The pair term of Eq. (4.66) for x_ij = x_i - x_j, r = |x_ij| > 0 (zero beyond 1.5 dx).
KOKKOS_INLINE_FUNCTION Real repulsive_force_factor(Real r, Real sound_speed, Real dx, Real h) {
  const Real reach = Real(1.5) * dx;
  if (!(r > 0) || r >= reach) return 0;
  const Real chi = 1 - r / reach;
  return Real(0.01) * sound_speed * sound_speed * chi * repulsive_force_shape(r / (Real(0.75) * h)) / (r * r);
}

/// Adds F_i to acceleration(i) for every node i of `list` (node -> boundary particle pairs).
template <class ExecSpace, int Dim, class MemorySpace>
void add_repulsive_wall_force(const ExecSpace& exec, const NeighbourList<MemorySpace>& list,
                              const VectorField<Dim, MemorySpace>& node_position,
                              const nondeduced_t<VectorField<Dim, MemorySpace>>& boundary_position, Real sound_speed,
                              Real dx, Real h, const nondeduced_t<VectorField<Dim, MemorySpace>>& acceleration) {
  Kokkos::parallel_for(
      "spsph::repulsive_wall_force", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()),
      KOKKOS_LAMBDA(const int i) {
        Real f[Dim] = {};
        for (int k = list.begin(i); k < list.end(i); ++k) {
          const auto pair = pair_geometry<Dim>(node_position, i, boundary_position, list.neighbour(k));
          const Real factor = repulsive_force_factor(pair.r, sound_speed, dx, h);
          for (int d = 0; d < Dim; ++d) f[d] += factor * pair.xij[d];
        }
        for (int d = 0; d < Dim; ++d) acceleration(i, d) += f[d];
      });
}

}  // namespace spsph
