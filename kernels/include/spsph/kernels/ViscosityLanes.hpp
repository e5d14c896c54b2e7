#pragma once
// The artificial viscosity Pi_ij (artificial_viscosity, MomentumRate.hpp: Eqs. (4.70)-(4.73) with
// its sign erratum) for SIMD lanes (core/LaneSimd.hpp), one pair per lane, rounded as the scalar
// function rounds it: its constants formed in the same order, its early return on u_ij . x_ij = 0
// as a select. Used by the loops over 8 or 4 targets at a time (StandardSphRatesLanes.hpp,
// StressParticleStageLanes.hpp), whose results are bitwise the scalar loops'.

#include <spsph/core/LaneSimd.hpp>

#if SPSPH_LANE_SIMD
#include <spsph/kernels/MomentumRate.hpp>

namespace spsph::detail {

struct ViscosityLanes {
  Real h = 0, h2 = 0, minus_alpha_c = 0, beta = 0;

  template <int Dim>
  explicit ViscosityLanes(const MomentumParameters<Dim>& params)
      : h(params.smoothing_length),
        h2(Real(0.01) * h * h),
        minus_alpha_c(-params.av_alpha * params.sound_speed),
        beta(params.av_beta) {}

  /// Pi_ij of each lane's pair from u_ij . x_ij, r_ij^2 and the two densities.
  simd::Reals operator()(const simd::Reals& u_dot_x, const simd::Reals& r2, const simd::Reals& rho_i,
                         const simd::Reals& rho_j) const {
    const simd::Reals zero = {};
    const simd::Reals approach = Real(0.5) * (u_dot_x - simd::abs(u_dot_x));  // min(u_ij . x_ij, 0)
    const simd::Reals phi = h * approach / (r2 + h2);
    const simd::Reals pi = (minus_alpha_c * phi + beta * phi * phi) / (Real(0.5) * (rho_i + rho_j));
    return u_dot_x == zero ? zero : pi;
  }
};

}  // namespace spsph::detail
#endif
