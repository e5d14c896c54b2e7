#pragma once
// The density difference that hydrostatics puts between two points of Tait water (thesis Eq. (8.49)
// solved for the density): with b a height z_ab below a in gravity g,
//
//   rho^H_ba = rho_w0 ((1 + x)^(1/gamma) - 1),  x = -rho_w0 g . x_ab / B,  x_ab = x_a - x_b,
//
// the correction of Fourtakas et al. (2019) to the density diffusion (kernels/WaterRates.hpp).
//
// Evaluated per pair and stage, so how matters. Between neighbours |x| = gamma |g| r / c0^2 is small
// (1e-5 to 1e-3: r < 2h and c0 ~ 10x the flow speed), where pow(1 + x, 1/gamma) - 1 both cancels
// (1 + x keeps x only to 1e-16 absolute, a relative error of 1e-16 / |x| in rho^H: 2.5e-12 for the
// 1.25 mm debris flow's |x| <= 4e-5), and its pow made the diffusion 73 % of the water's pair loop
// there (bench/README). The binomial series
//
//   (1 + x)^alpha - 1 = sum_k a_k x^k,  a_1 = alpha,  a_k = a_(k-1) (alpha - k + 1) / k,  alpha = 1/gamma,
//
// has |a_k| <= alpha for alpha in (0, 1] (gamma >= 1, TaitWater::validate), so what the first K
// terms leave out is below |x|^K / (1 - |x|) of the first: at or below double rounding with K = 4
// for |x| <= 1e-4 and K = 8 for |x| <= 1e-2. Beyond, expm1(alpha log1p(x)), which does not cancel
// either.

#include <spsph/core/Math.hpp>
#include <spsph/core/Types.hpp>
#include <spsph/core/materials/TaitWater.hpp>

namespace spsph {

struct TaitHydrostaticDensity {
  static constexpr int kTerms = 8;
  static constexpr Real kSeriesLimit = 1e-2;  ///< |x| up to which the series is used
  /// Most pairs of a fine resolution have |x| <= 1e-4 (the 1.25 mm debris flow: 4e-5), where 4
  /// terms leave out less than |x|^4 = 1e-16 of the first.
  static constexpr int kShortTerms = 4;
  static constexpr Real kShortSeriesLimit = 1e-4;

  Real reference_density = 0;       ///< rho_w0 [kg/m^3]
  Real density_over_stiffness = 0;  ///< rho_w0 / B [s^2/m^2]
  Real alpha = 1;                   ///< 1 / gamma
  Real coefficient[kTerms] = {};    ///< a_1 .. a_8

  /// Host or device; the water must be valid (gamma >= 1).
  static KOKKOS_INLINE_FUNCTION TaitHydrostaticDensity of(const TaitWater& water) {
    TaitHydrostaticDensity h;
    h.reference_density = water.reference_density;
    h.density_over_stiffness = water.reference_density / water.stiffness();
    h.alpha = 1 / water.exponent;
    Real a = h.alpha;
    for (int k = 0; k < kTerms; ++k) {
      h.coefficient[k] = a;
      a *= (h.alpha - (k + 1)) / (k + 2);
    }
    return h;
  }

  /// (1 + x)^(1/gamma) - 1 without cancellation.
  KOKKOS_INLINE_FUNCTION Real relative_density_minus_one(Real x) const {
    const Real magnitude = math::abs(x);
    if (magnitude <= kShortSeriesLimit) return series<kShortTerms>(x);
    if (magnitude <= kSeriesLimit) return series<kTerms>(x);
    return math::expm1(alpha * math::log1p(x));  // also for NaN
  }

  /// The first `Terms` terms of the series, by Horner's rule.
  template <int Terms>
  KOKKOS_INLINE_FUNCTION Real series(Real x) const {
    Real sum = coefficient[Terms - 1];
    for (int k = Terms - 2; k >= 0; --k) sum = coefficient[k] + x * sum;
    return x * sum;
  }

  /// rho^H_ba for g . x_ab (`g_dot_xab` [m^2/s^2], x_ab = x_a - x_b) [kg/m^3].
  KOKKOS_INLINE_FUNCTION Real operator()(Real g_dot_xab) const {
    return reference_density * relative_density_minus_one(-density_over_stiffness * g_dot_xab);
  }
};

}  // namespace spsph
