#pragma once
// Weakly compressible water: Tait's equation of state (thesis Section 8.4.6)
//
//   p_w = B ((rho_w / rho_w0)^gamma - 1),  B = c0^2 rho_w0 / gamma              Eq. (8.49), L2820
//   c^2 = dp_w / drho_w = (B gamma / rho_w0) (rho_w / rho_w0)^(gamma - 1)          Eq. (8.50)
//
// (8.50) prints rho_0 for rho_w0. c0 is a numerical sound speed, about 10x the fastest expected flow
// (density fluctuations below 1 %), not water's real 1480 m/s, which would make the Courant step
// excessively small (L2812, L2820). The water is inviscid (L2663): its stress is -p_w I (8.21).

#include <spsph/core/Math.hpp>
#include <spsph/core/Types.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace spsph {

struct TaitWater {
  Real reference_density = 1000;  ///< rho_w0 [kg/m^3]
  Real sound_speed = 0;           ///< c0 [m/s], the numerical sound speed at rho_w0
  Real exponent = 7;              ///< gamma [-]

  /// Host only. Written so that NaN fails too.
  void validate() const {
    if (!(reference_density > 0 && std::isfinite(reference_density)))
      throw std::invalid_argument("TaitWater: reference_density must be > 0 (got " + std::to_string(reference_density) +
                                  ")");
    if (!(sound_speed > 0 && std::isfinite(sound_speed)))
      throw std::invalid_argument("TaitWater: sound_speed must be > 0 (got " + std::to_string(sound_speed) + ")");
    if (!(exponent >= 1 && std::isfinite(exponent)))
      throw std::invalid_argument("TaitWater: exponent must be >= 1 (got " + std::to_string(exponent) + ")");
  }

  /// B = c0^2 rho_w0 / gamma [Pa].
  KOKKOS_INLINE_FUNCTION Real stiffness() const { return sound_speed * sound_speed * reference_density / exponent; }

  /// p_w(rho_w), Eq. (8.49) [Pa].
  KOKKOS_INLINE_FUNCTION Real pressure(Real density) const {
    return stiffness() * density_ratio_power_minus_one(density);
  }

  /// (rho_w / rho_w0)^gamma - 1. For an integer gamma (7, the usual; 1 to 64) by squaring in
  /// delta = (rho_w - rho_w0) / rho_w0 with (1 + a)(1 + b) - 1 = a + b + ab: no pow (per node and
  /// stage, 1800 calls per 200 steps of the debris flow), and no cancellation: pow(rho_w / rho_w0,
  /// gamma) - 1 keeps delta only to 1e-16 absolute, which for |delta| ~ 1e-3 is 1e-13 of p_w.
  /// Other exponents: pow.
  KOKKOS_INLINE_FUNCTION Real density_ratio_power_minus_one(Real density) const {
    if (!(exponent >= 1 && exponent <= 64 && exponent == math::floor(exponent)))
      return math::pow(density / reference_density, exponent) - 1;
    const Real delta = (density - reference_density) / reference_density;  // the difference is exact near rho_w0
    Real result = 0, power = delta;                                        // (1 + delta)^0 - 1, (1 + delta)^(2^i) - 1
    for (int remaining = static_cast<int>(exponent); remaining > 0; remaining >>= 1) {
      if (remaining & 1) result = result + power + result * power;
      if (remaining > 1) power = 2 * power + power * power;
    }
    return result;
  }

  /// The local sound speed c(rho_w), Eq. (8.50) [m/s].
  KOKKOS_INLINE_FUNCTION Real local_sound_speed(Real density) const {
    return sound_speed * math::sqrt(math::pow(density / reference_density, exponent - 1));
  }

  /// The inverse of Eq. (8.49): the density at pressure p (p > -B) [kg/m^3].
  KOKKOS_INLINE_FUNCTION Real density_at(Real pressure) const {
    return reference_density * math::pow(1 + pressure / stiffness(), 1 / exponent);
  }
};

}  // namespace spsph
