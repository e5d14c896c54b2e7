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

/// Row a of the stress tensor dotted with a Dim-vector g: (sigma . g)_a.
template <int Dim>
KOKKOS_INLINE_FUNCTION Real stress_row_dot(const SymTensor& s, int a, const Vec<Dim>& g) {
  const Real row[3][3] = {{s.xx, s.xy, s.xz}, {s.xy, s.yy, s.yz}, {s.xz, s.yz, s.zz}};
  Real r = 0;
  for (int b = 0; b < Dim; ++b) r += row[a][b] * g[b];
  return r;
}

/// Artificial viscous pressure Pi_ij of Eqs. (4.71)-(4.73) for one material (equal h, c).
KOKKOS_INLINE_FUNCTION Real artificial_viscosity(Real u_dot_x, Real r2, Real h, Real c, Real rho_i, Real rho_j,
                                                 Real alpha, Real beta) {
  if (u_dot_x >= 0) return 0;  // only for approaching particles
  const Real phi = h * u_dot_x / (r2 + Real(0.01) * h * h);
  return (-alpha * c * phi + beta * phi * phi) / (Real(0.5) * (rho_i + rho_j));
}

template <class ExecSpace, int Dim, class MemorySpace, class Kernel, class StressView>
void compute_momentum_rate(const ExecSpace& exec, const NeighbourList<MemorySpace>& list,
                           const VectorField<Dim, MemorySpace>& position,
                           const nondeduced_t<VectorField<Dim, MemorySpace>>& velocity,
                           const nondeduced_t<ScalarField<MemorySpace>>& mass,
                           const nondeduced_t<ScalarField<MemorySpace>>& density, const StressView& stress,
                           const Kernel& kernel, const MomentumParameters<Dim>& params,
                           const nondeduced_t<TensorField<Dim, MemorySpace>>& cspm_correction,
                           const nondeduced_t<VectorField<Dim, MemorySpace>>& acceleration) {
  const bool use_av = params.av_alpha > 0 || params.av_beta > 0;
  Kokkos::parallel_for(
      "spsph::momentum_rate", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()), KOKKOS_LAMBDA(const int i) {
        const SymTensor si = load_stress<Dim>(stress, i);
        const Real rho_i = density(i);
        Real acc[Dim] = {};
        for (int k = list.begin(i); k < list.end(i); ++k) {
          const int j = list.neighbour(k);
          if (j == i) continue;
          const auto pair = pair_geometry<Dim>(position, i, position, j);
          const auto dw = kernel.gradient(pair.xij, pair.r);
          const SymTensor sj = load_stress<Dim>(stress, j);
          const Real rho_j = density(j);
          if (params.cspm) {
            const auto dwc = corrected_gradient<Dim>(dw, cspm_correction, i);
            const Real factor = mass(j) / (rho_j * rho_i);
            const SymTensor ds = sj - si;
            for (int a = 0; a < Dim; ++a) acc[a] += factor * stress_row_dot<Dim>(ds, a, dwc);
          } else {
            const SymTensor sym = (1 / (rho_i * rho_i)) * si + (1 / (rho_j * rho_j)) * sj;
            for (int a = 0; a < Dim; ++a) acc[a] += mass(j) * stress_row_dot<Dim>(sym, a, dw);
          }
          if (use_av) {
            Real u_dot_x = 0;
            for (int d = 0; d < Dim; ++d) u_dot_x += (velocity(i, d) - velocity(j, d)) * pair.xij[d];
            const Real pi = artificial_viscosity(u_dot_x, pair.r * pair.r, params.smoothing_length, params.sound_speed,
                                                 rho_i, rho_j, params.av_alpha, params.av_beta);
            for (int a = 0; a < Dim; ++a) acc[a] -= mass(j) * pi * dw[a];
          }
        }
        for (int a = 0; a < Dim; ++a)
          acceleration(i, a) = acc[a] + params.body_force[a] - params.damping * velocity(i, a);
      });
}

}  // namespace spsph
