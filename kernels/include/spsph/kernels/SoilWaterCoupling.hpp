#pragma once
// The soil-water interaction terms of the two-phase model (thesis Sections 8.4.1, 8.4.3, 8.4.7):
// the pore-pressure gradient on the soil nodes in the Bui & Fukagawa (2013) form and the drag R.
// The CSPM (Shepard) transfers between the two node sets, Eqs. (8.35), (8.41), (8.55), are
// shepard_interpolate (ShepardInterpolation.hpp) over cross lists.
//
// Pore-pressure gradient on soil node i, over its soil neighbours k (p_w interpolated onto both):
//   -(phi_s / rho^(s)) grad p_w ~ -phi_s,i sum_k m_k (p_k - p_i) / (rho_i^(s) rho_k^(s)) grad_i W_ik
// Erratum fixed (spec 1.7): (8.42)-(8.43) print (p_i - p_k) with the leading minus, which with
// grad_i W_ik = (x_i - x_k) W'/r (4.16) pushes soil down a pressure gradient; the submerged-soil
// test then gives d sigma'_yy / dy = phi_s (rho_s + rho_w) g (24.7 kPa/m in Table 8.1's case)
// instead of the buoyant (gamma_sat - gamma_w) = 10.99 kPa/m.
//
// Optionally (not in the thesis) the gradient is CSPM-corrected, Eqs. (4.79)-(4.81): at the soil's
// free surface and walls the sum over soil nodes is one-sided and gives about half the gradient,
// i.e. half the buoyancy on the top rows, whose extra weight then loads the whole sample.
//
// Drag (8.23)-(8.25), (8.51)-(8.54), with P = 1 and l = 1 as in the thesis:
//   C_D = phi_s phi_w (rho_s - rho_w) g / (U_t F(Re_p)),  F = (rho_w / rho_s)(phi_w / phi_s)^3 Re_p / 180
// and R = C_D (u_w - u_s) |u_w - u_s| (the thesis's quadratic law, dimensionally inconsistent with
// l = 1: its C_D is a linear coefficient, kg m^-3 s^-1) or R = C_D (u_w - u_s) (linear, consistent).
// R is added to the soil (+R / rho^(s)) and subtracted from the water (-R / rho^(w)), each on its
// own nodes with the other phase's velocity interpolated there, so the exchange is not exactly
// antisymmetric (spec 1.11). phi_w is bounded below by min_water_fraction in C_D, which grows as
// phi_s^4 / phi_w^2 when the pores close.

#include <spsph/core/Math.hpp>
#include <spsph/core/Types.hpp>
#include <spsph/kernels/CspmCorrection.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/PairKernelCache.hpp>

namespace spsph {

enum class DragLaw { None, Quadratic, Linear };

struct DragParameters {
  DragLaw law = DragLaw::None;
  Real grain_density = 0;          // rho_s, intrinsic [kg/m^3]
  Real water_density = 0;          // rho_w [kg/m^3]
  Real gravity = 9.81;             // g in C_D [m/s^2]
  Real terminal_velocity = 0;      // U_t [m/s]
  Real particle_reynolds = 0;      // Re_p [-]
  Real min_water_fraction = 0.05;  // lower bound of phi_w in C_D

  /// C_D of Eq. (8.25) [kg m^-3 s^-1]; 0 without soil.
  KOKKOS_INLINE_FUNCTION Real coefficient(Real phi_s) const {
    if (!(phi_s > 0)) return 0;
    const Real phi_w = math::max(1 - phi_s, min_water_fraction);
    const Real ratio = phi_w / phi_s;
    const Real f = water_density / grain_density * ratio * ratio * ratio * particle_reynolds / 180;
    return phi_s * phi_w * (grain_density - water_density) * gravity / (terminal_velocity * f);
  }
  /// R for the relative velocity du = u_w - u_s at a point with solid fraction phi_s.
  template <int Dim>
  KOKKOS_INLINE_FUNCTION void force(Real phi_s, const Real (&du)[Dim], Real (&r)[Dim]) const {
    Real scale = coefficient(phi_s);
    if (law == DragLaw::Quadratic) {
      Real speed2 = 0;
      for (int d = 0; d < Dim; ++d) speed2 += du[d] * du[d];
      scale *= math::sqrt(speed2);
    }
    for (int d = 0; d < Dim; ++d) r[d] = law == DragLaw::None ? Real(0) : scale * du[d];
  }
};

/// Adds the pore-pressure term to the soil acceleration (erratum-fixed (8.42)); `phi_s` = rho^(s) /
/// rho_s of each soil node, `pressure` the pore pressure interpolated onto the soil nodes,
/// `correction` the CSPM inverse matrices (empty: uncorrected, as the thesis).
template <class ExecSpace, int Dim, class MemorySpace>
void add_pore_pressure_gradient(const ExecSpace& exec, const NeighbourList<MemorySpace>& list,
                                const PairKernelCache<Dim, MemorySpace>& pairs, const ScalarField<MemorySpace>& mass,
                                const ScalarField<MemorySpace>& density, const ScalarField<MemorySpace>& solid_fraction,
                                const ScalarField<MemorySpace>& pressure,
                                const nondeduced_t<TensorField<Dim, MemorySpace>>& correction,
                                const nondeduced_t<VectorField<Dim, MemorySpace>>& acceleration) {
  Kokkos::parallel_for(
      "spsph::pore_pressure_gradient", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()),
      KOKKOS_LAMBDA(const int i) {
        Real g[Dim] = {};
        const Real p_i = pressure(i), rho_i = density(i);
        for (int k = list.begin(i); k < list.end(i); ++k) {
          const int j = list.neighbour(k);
          if (j == i) continue;
          const Real f = mass(j) * (pressure(j) - p_i) / (rho_i * density(j));
          for (int d = 0; d < Dim; ++d) g[d] += f * pairs.grad_w(k, d);
        }
        Vec<Dim> raw;
        for (int d = 0; d < Dim; ++d) raw[d] = g[d];
        const auto grad = corrected_gradient<Dim>(raw, correction, i);
        for (int d = 0; d < Dim; ++d) acceleration(i, d) -= solid_fraction(i) * grad[d];
      });
}

/// Adds sign R / rho^(p) to the acceleration of every node of a phase: R from the node's own
/// velocity and the other phase's velocity interpolated onto it (du = u_w - u_s; `own_is_soil`
/// says which is which), with the node's solid fraction; sign +1 for soil, -1 for water, and
/// `partial_density` rho^(s) or rho^(w) = phi_w rho_w.
template <class ExecSpace, int Dim, class MemorySpace>
void add_drag(const ExecSpace& exec, const DragParameters& drag, bool own_is_soil,
              const VectorField<Dim, MemorySpace>& own_velocity,
              const nondeduced_t<VectorField<Dim, MemorySpace>>& other_velocity,
              const ScalarField<MemorySpace>& solid_fraction, const ScalarField<MemorySpace>& partial_density,
              const nondeduced_t<VectorField<Dim, MemorySpace>>& acceleration) {
  if (drag.law == DragLaw::None) return;
  const Real sign = own_is_soil ? 1 : -1;
  Kokkos::parallel_for(
      "spsph::drag", Kokkos::RangePolicy<ExecSpace>(exec, 0, own_velocity.extent(0)), KOKKOS_LAMBDA(const int i) {
        Real du[Dim], r[Dim];
        for (int d = 0; d < Dim; ++d)
          du[d] = own_is_soil ? other_velocity(i, d) - own_velocity(i, d) : own_velocity(i, d) - other_velocity(i, d);
        drag.force<Dim>(solid_fraction(i), du, r);
        for (int d = 0; d < Dim; ++d) acceleration(i, d) += sign * r[d] / partial_density(i);
      });
}

}  // namespace spsph
