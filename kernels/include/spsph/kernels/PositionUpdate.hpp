#pragma once
// Position update once per step, after RK4:
//   x^{t+dt} = x^t + dt (u^{t+dt} + u^t) / 2                                 Eqs. (4.113)-(4.114)
// or XSPH
//   x^{t+dt} = x^t + dt (u_i^{t+dt} + eps sum_j (m_j / rho_j) (u_j - u_i) W_ij)   Eq. (4.115)
// Erratum: (4.115) as printed multiplies the velocity difference by grad W_ij; XSPH (Monaghan 1989)
// averages with W_ij itself, which is what the smoothing argument of Section 4.3 describes.

#include <spsph/core/Types.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/ParticleViews.hpp>
#include <spsph/kernels/ShepardInterpolation.hpp>

namespace spsph {

/// Adds this step's move to `displacement` (the accumulated displacement since t = 0) and, when
/// `move_particles`, to `position`. Small-displacement cases keep positions fixed but still report
/// displacements. `step_scratch` holds the moves so that XSPH reads unmoved neighbours, and
/// `volume_scratch` the sources' V_j = m_j / rho_j of XSPH (once per particle, not once per pair: the
/// same quotient, so the same bits). `kernel_values`: W_ij of `list` at these positions (a
/// PairKernelCache filled with values), or empty to evaluate the kernel here; either gives the same
/// bits.
template <class ExecSpace, int Dim, class MemorySpace, class Kernel>
void update_positions(
    const ExecSpace& exec, const NeighbourList<MemorySpace>& list,
    const Kokkos::View<Real*, MemorySpace>& kernel_values, const VectorField<Dim, MemorySpace>& position,
    const nondeduced_t<VectorField<Dim, MemorySpace>>& velocity_new,
    const nondeduced_t<VectorField<Dim, MemorySpace>>& velocity_old, const nondeduced_t<ScalarField<MemorySpace>>& mass,
    const nondeduced_t<ScalarField<MemorySpace>>& density, const Kernel& kernel, Real dt, Real xsph_epsilon,
    bool move_particles, const nondeduced_t<VectorField<Dim, MemorySpace>>& displacement,
    const nondeduced_t<VectorField<Dim, MemorySpace>>& step_scratch, ParticleVolumes<MemorySpace>& volume_scratch) {
  const std::size_t n = position.extent(0);
  if (xsph_epsilon > 0) update_particle_volumes(exec, mass, density, volume_scratch);
  const auto volume = volume_scratch.volume;
  const bool cached = kernel_values.extent(0) >= list.num_pairs();
  Kokkos::parallel_for(
      "spsph::position_update", Kokkos::RangePolicy<ExecSpace>(exec, 0, n), KOKKOS_LAMBDA(const int i) {
        Real v[Dim];
        if (xsph_epsilon > 0) {
          for (int d = 0; d < Dim; ++d) v[d] = velocity_new(i, d);
          for (int k = list.begin(i); k < list.end(i); ++k) {
            const int j = list.neighbour(k);
            const Real wij = cached ? kernel_values(k) : kernel.value(pair_geometry<Dim>(position, i, position, j).r);
            const Real w = volume(j) * wij;
            for (int d = 0; d < Dim; ++d) v[d] += xsph_epsilon * w * (velocity_new(j, d) - velocity_new(i, d));
          }
        } else {
          for (int d = 0; d < Dim; ++d) v[d] = Real(0.5) * (velocity_new(i, d) + velocity_old(i, d));
        }
        for (int d = 0; d < Dim; ++d) step_scratch(i, d) = dt * v[d];
      });
  Kokkos::parallel_for(
      "spsph::position_move", Kokkos::RangePolicy<ExecSpace>(exec, 0, n), KOKKOS_LAMBDA(const int i) {
        for (int d = 0; d < Dim; ++d) {
          displacement(i, d) += step_scratch(i, d);
          if (move_particles) position(i, d) += step_scratch(i, d);
        }
      });
}

/// Displacement only, positions held fixed: s += dt (u^{t+dt} + u^t) / 2, the move of Eq. (4.113).
template <class ExecSpace, int Dim, class MemorySpace>
void integrate_displacement(const ExecSpace& exec, const VectorField<Dim, MemorySpace>& displacement,
                            const nondeduced_t<VectorField<Dim, MemorySpace>>& velocity_old,
                            const nondeduced_t<VectorField<Dim, MemorySpace>>& velocity_new, Real dt) {
  Kokkos::parallel_for(
      "spsph::integrate_displacement", Kokkos::RangePolicy<ExecSpace>(exec, 0, displacement.extent(0)),
      KOKKOS_LAMBDA(const int i) {
        for (int d = 0; d < Dim; ++d) displacement(i, d) += Real(0.5) * dt * (velocity_old(i, d) + velocity_new(i, d));
      });
}

/// target += increment: a position correction (a particle-shifting vector) added to the
/// displacement, or a move (the interpolated node moves of XSPH stress-points) added to positions.
template <class ExecSpace, int Dim, class MemorySpace>
void add_vector_field(const ExecSpace& exec, const VectorField<Dim, MemorySpace>& increment,
                      const nondeduced_t<VectorField<Dim, MemorySpace>>& target) {
  Kokkos::parallel_for(
      "spsph::add_vector_field", Kokkos::RangePolicy<ExecSpace>(exec, 0, target.extent(0)), KOKKOS_LAMBDA(const int i) {
        for (int d = 0; d < Dim; ++d) target(i, d) += increment(i, d);
      });
}

}  // namespace spsph
