#pragma once
// Acceleration of the SPH nodes (the F_1 of Eq. (4.105)):
//
//   du_i/dt = sum_j m_j (sigma_i / rho_i^2 + sigma_j / rho_j^2 - Pi_ij I) . grad W_ij + b - mu_d u_i
//
// the momentum-conserving symmetric form (4.37) with Monaghan's artificial viscosity (4.70)-(4.73)
// and the damping force (4.74). Erratum: (4.70) prints "+ Pi_ij I". With tension-positive stress,
// sigma / rho^2 plays the role of -p / rho^2, so a viscous pressure Pi_ij >= 0 must enter with a
// minus sign to dissipate; as printed it would feed energy into approaching particles.
//
// With CSPM (small-displacement cases with boundary conditions imposed on nodes, Section 5.3) the
// stress divergence uses the corrected difference form (1/rho_i) sum_j V_j (sigma_j - sigma_i) .
// grad~W_ij instead, which is exact for a linear stress field even at a free boundary; the
// viscosity term stays symmetric.

#include <spsph/core/Math.hpp>
#include <spsph/core/SymTensor.hpp>
#include <spsph/core/Types.hpp>
#include <spsph/kernels/CspmCorrection.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/ShepardInterpolation.hpp>

namespace spsph {

template <int Dim>
struct MomentumParameters {
  Real av_alpha = 0;     // alpha_Pi
  Real av_beta = 0;      // beta_Pi
  Real sound_speed = 0;  // c (one material: c_ij = c)
  Real smoothing_length = 0;
  Vec<Dim> body_force{};  // b [m/s^2], e.g. ramped gravity
  Real damping = 0;       // mu_d [1/s]
  bool cspm = false;      // corrected difference form of the stress divergence
};

/// The in-plane (Dim x Dim) block of a stress-point's or node's stress: the tensor f^sigma of
/// Eq. (3.62) whose divergence drives the momentum equation.
template <int Dim, class StressView>
KOKKOS_INLINE_FUNCTION void load_stress_matrix(const StressView& stress, int i, Real (&m)[Dim][Dim]) {
  using L = StressLayout<Dim>;
  m[0][0] = stress(i, L::xx);
  if constexpr (Dim >= 2) {
    m[1][1] = stress(i, L::yy);
    m[0][1] = m[1][0] = stress(i, StressLayout<Dim>::xy);
  }
  if constexpr (Dim == 3) {
    m[2][2] = stress(i, L::zz);
    m[0][2] = m[2][0] = stress(i, StressLayout<3>::xz);
    m[1][2] = m[2][1] = stress(i, StressLayout<3>::yz);
  }
}

/// Artificial viscous pressure Pi_ij of Eqs. (4.71)-(4.73) for one material (equal h, c): non-zero
/// only for approaching particles, u_ij . x_ij < 0. Without a branch on that sign: in a flowing
/// body it varies from pair to pair, and the mispredicted branch cost more than the two divisions
/// it saved on receding pairs (bench/README, "The viscosity's branch"). 0.5 (v - |v|) is v exactly
/// for v < 0 (v + v and the halving are exact) and +0 for v > 0, where Pi is then +0 as the early
/// return gave, so the values are bitwise those of the branch (but for u_ij . x_ij = +inf, a
/// diverged state, which now gives NaN instead of 0). Pairs with u_ij . x_ij = 0 exactly (a body
/// at rest, or moving rigidly: colliding rings in free flight) still skip the divisions: that
/// branch goes the same way for whole regions, so it is predicted.
KOKKOS_INLINE_FUNCTION Real artificial_viscosity(Real u_dot_x, Real r2, Real h, Real c, Real rho_i, Real rho_j,
                                                 Real alpha, Real beta) {
  if (u_dot_x == 0) return 0;
  const Real approach = Real(0.5) * (u_dot_x - math::abs(u_dot_x));  // min(u_ij . x_ij, 0)
  const Real phi = h * approach / (r2 + Real(0.01) * h * h);
  return (-alpha * c * phi + beta * phi * phi) / (Real(0.5) * (rho_i + rho_j));
}

/// Adds the contribution of neighbour j to the acceleration of node i: the stress term (symmetric
/// form, or with CSPM the corrected difference form) and the artificial viscosity. si, sj are the
/// in-plane stress blocks, `dw` is grad_i W_ij, `dwc` its CSPM-corrected version (= dw without
/// CSPM), u_ij = u_i - u_j, x_ij = x_i - x_j, r2 = |x_ij|^2. Hot loop: one division per pair.
template <int Dim>
KOKKOS_INLINE_FUNCTION void accumulate_momentum_pair(const MomentumParameters<Dim>& params, const Real (&si)[Dim][Dim],
                                                     const Real (&sj)[Dim][Dim], Real rho_i, Real rho_j, Real mass_j,
                                                     const Vec<Dim>& uij, const Vec<Dim>& xij, Real r2,
                                                     const Vec<Dim>& dw, const Vec<Dim>& dwc, Real (&acc)[Dim]) {
  const Real inv_rho_j = 1 / rho_j;
  if (params.cspm) {
    const Real factor = mass_j * inv_rho_j / rho_i;
    for (int a = 0; a < Dim; ++a)
      for (int b = 0; b < Dim; ++b) acc[a] += factor * (sj[a][b] - si[a][b]) * dwc[b];
  } else {
    const Real ci = mass_j / (rho_i * rho_i), cj = mass_j * inv_rho_j * inv_rho_j;
    for (int a = 0; a < Dim; ++a)
      for (int b = 0; b < Dim; ++b) acc[a] += (ci * si[a][b] + cj * sj[a][b]) * dw[b];
  }
  if (params.av_alpha > 0 || params.av_beta > 0) {
    Real u_dot_x = 0;
    for (int d = 0; d < Dim; ++d) u_dot_x += uij[d] * xij[d];
    const Real pi = artificial_viscosity(u_dot_x, r2, params.smoothing_length, params.sound_speed, rho_i, rho_j,
                                         params.av_alpha, params.av_beta);
    for (int a = 0; a < Dim; ++a) acc[a] -= mass_j * pi * dw[a];
  }
}

/// The body force and damping terms, added once per node with velocity u_i.
template <int Dim>
KOKKOS_INLINE_FUNCTION void finish_acceleration(const MomentumParameters<Dim>& params, const Vec<Dim>& ui,
                                                Real (&acc)[Dim]) {
  for (int a = 0; a < Dim; ++a) acc[a] += params.body_force[a] - params.damping * ui[a];
}
template <int Dim, class VelocityView>
KOKKOS_INLINE_FUNCTION void finish_acceleration(const MomentumParameters<Dim>& params, const VelocityView& velocity,
                                                int i, Real (&acc)[Dim]) {
  Vec<Dim> ui;
  for (int d = 0; d < Dim; ++d) ui[d] = velocity(i, d);
  finish_acceleration<Dim>(params, ui, acc);
}

}  // namespace spsph
