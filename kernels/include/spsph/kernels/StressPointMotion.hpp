#pragma once
// Stress-point position updates of Stress-Particle SPH (thesis Section 6.0):
//   (A) follow-the-node: x_sp = x_owner + d_sp with the constant offset d_sp of the configuration;
//   (D) interpolated velocity: x_sp += dt (u_sp^n + u_sp^{n+1}) / 2, Eq. (4.113) with the velocity
//       interpolated from the nodes; with XSPH, x_sp += sum_j phi_sj dx_j, the nodes' XSPH moves
//       (4.115) interpolated, so that stress-points follow the same smoothed velocity as the nodes;
//   (E) concentration criterion (Section 6.4.1): after (D), the stress-points of a node whose
//       stress-point concentration C_i = sum_j V_j W_ij (Eq. (6.1)) fell below a fraction of its
//       initial value go back to their original offsets;
//   (F) velocity-vector approach (Section 6.4.2): a node's two stress-points sit at x_i +- (r_x, r_y),
//       aligned with its velocity (Eqs. (6.2)-(6.3)), each component pushed out by dx/3 when below
//       dx/5 (the staggering fix, Eqs. (6.4)-(6.5)); a motion filter re-orients only nodes that
//       moved more than s_tol over the last n_t steps and freezes the others' offsets.

#include <spsph/core/Math.hpp>
#include <spsph/core/Types.hpp>
#include <spsph/kernels/NeighbourList.hpp>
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

/// (E), Eq. (6.1): C_i = sum_j (m_j / rho_j) W_ij over node i's stress-point neighbours.
template <class ExecSpace, int Dim, class MemorySpace, class Kernel>
void stress_point_concentration(const ExecSpace& exec, const NeighbourList<MemorySpace>& to_points,
                                const VectorField<Dim, MemorySpace>& node_position,
                                const nondeduced_t<VectorField<Dim, MemorySpace>>& sp_position,
                                const nondeduced_t<ScalarField<MemorySpace>>& sp_mass,
                                const nondeduced_t<ScalarField<MemorySpace>>& sp_density, const Kernel& kernel,
                                const nondeduced_t<ScalarField<MemorySpace>>& concentration) {
  Kokkos::parallel_for(
      "spsph::stress_point_concentration", Kokkos::RangePolicy<ExecSpace>(exec, 0, to_points.num_targets()),
      KOKKOS_LAMBDA(const int i) {
        Real c = 0;
        for (int k = to_points.begin(i); k < to_points.end(i); ++k) {
          const int j = to_points.neighbour(k);
          c += sp_mass(j) / sp_density(j) * kernel.value(pair_geometry<Dim>(node_position, i, sp_position, j).r);
        }
        concentration(i) = c;
      });
}

/// (E): stress-points of nodes with C_i < threshold C_i^0 return to x_owner + d_sp^0. Returns the
/// number of stress-points moved.
template <class ExecSpace, int Dim, class MemorySpace>
int reset_dilute_stress_points(const ExecSpace& exec, const ScalarField<MemorySpace>& concentration,
                               const ScalarField<MemorySpace>& initial_concentration, Real threshold,
                               const IndexField<MemorySpace>& owner, const VectorField<Dim, MemorySpace>& node_position,
                               const nondeduced_t<VectorField<Dim, MemorySpace>>& initial_offset,
                               const nondeduced_t<VectorField<Dim, MemorySpace>>& sp_position) {
  int moved = 0;
  Kokkos::parallel_reduce(
      "spsph::reset_dilute_stress_points", Kokkos::RangePolicy<ExecSpace>(exec, 0, sp_position.extent(0)),
      KOKKOS_LAMBDA(const int j, int& n) {
        const int i = owner(j);
        if (!(concentration(i) < threshold * initial_concentration(i))) return;
        for (int d = 0; d < Dim; ++d) sp_position(j, d) = node_position(i, d) + initial_offset(j, d);
        ++n;
      },
      moved);
  return moved;
}

/// (F), motion filter: mobile(i) = |x_i - x_i^ref| > s_tol; then x^ref = x (every n_t steps).
template <class ExecSpace, int Dim, class MemorySpace>
void update_mobility(const ExecSpace& exec, const VectorField<Dim, MemorySpace>& node_position,
                     const nondeduced_t<VectorField<Dim, MemorySpace>>& reference_position, Real s_tol,
                     const FlagField<MemorySpace>& mobile) {
  Kokkos::parallel_for(
      "spsph::update_mobility", Kokkos::RangePolicy<ExecSpace>(exec, 0, node_position.extent(0)),
      KOKKOS_LAMBDA(const int i) {
        Real s2 = 0;
        for (int d = 0; d < Dim; ++d) {
          const Real ds = node_position(i, d) - reference_position(i, d);
          s2 += ds * ds;
          reference_position(i, d) = node_position(i, d);
        }
        mobile(i) = s2 > s_tol * s_tol ? 1u : 0u;
      });
}

/// (F), Eqs. (6.2)-(6.5), 2D, two stress-points per node (numbered 2i, 2i+1): for mobile nodes
/// with u != 0 the offsets become +-(r_x, r_y) = +-r u / |u|, a component below `stagger_min`
/// (dx/5) grown by `stagger_shift` (dx/3) with its sign kept (+ for an exact 0); other nodes keep
/// their offsets. Writes the offsets only; follow_owner_nodes then places the stress-points.
template <class ExecSpace, class MemorySpace>
void orient_by_velocity(const ExecSpace& exec, const VectorField<2, MemorySpace>& node_velocity,
                        const FlagField<MemorySpace>& mobile, Real r, Real stagger_min, Real stagger_shift,
                        const VectorField<2, MemorySpace>& offset) {
  Kokkos::parallel_for(
      "spsph::orient_by_velocity", Kokkos::RangePolicy<ExecSpace>(exec, 0, node_velocity.extent(0)),
      KOKKOS_LAMBDA(const int i) {
        const Real ux = node_velocity(i, 0), uy = node_velocity(i, 1);
        const Real speed = math::sqrt(ux * ux + uy * uy);
        if (!mobile(i) || !(speed > 0)) return;  // frozen (filter), or no direction to align with
        Real rc[2] = {r * ux / speed, r * uy / speed};
        for (int d = 0; d < 2; ++d)
          if (math::abs(rc[d]) < stagger_min) rc[d] = (rc[d] < 0 ? -1 : 1) * (math::abs(rc[d]) + stagger_shift);
        for (int d = 0; d < 2; ++d) {
          offset(2 * i, d) = rc[d];
          offset(2 * i + 1, d) = -rc[d];
        }
      });
}

}  // namespace spsph
