#pragma once
// Perfectly plastic Drucker-Prager soil with a non-associated flow rule (thesis Section 3.3.2,
// after Bui et al. 2008), and the stress return of Section 4.3.1.
//
//   yield function     f = sqrt(J2) + alpha_phi I1 - k_c                          Eq. (3.25)
//   constants          alpha_phi = tan(phi) / sqrt(9 + 12 tan^2 phi),
//                      k_c = 3 c / sqrt(9 + 12 tan^2 phi)                         Eq. (3.26)
//                      (the plane-strain match of Drucker-Prager to Mohr-Coulomb)
//   plastic potential  g = sqrt(J2) + 3 I1 sin(psi)                               Eq. (3.34)
//   stress rate        sigma_dot = 2G e_dot + K eps_dot_kk I
//                                  - lambda_dot (9 K sin(psi) I + (G / sqrt(J2)) s)  Eq. (3.35)
//   plastic multiplier lambda_dot = (3 alpha_phi K eps_dot_kk + (G / sqrt(J2)) s : eps_dot)
//                                   / (27 alpha_phi K sin(psi) + G)                  Eq. (3.36)
//
// Errata fixed here (see also shared/spec/cases-ch5-6.md, "Typos in the printed equations"):
//   - Eq. (3.35) prints "G / (sqrt(J2) s)"; it is (G / sqrt(J2)) s, as substituting dg/dsigma =
//     s / (2 sqrt(J2)) + 3 sin(psi) I into Eq. (3.29) gives.
//   - Eq. (3.36) prints the first numerator term as 3 alpha_phi eps_dot_kk, without K. Eq. (3.33)
//     with f and g above gives 3 alpha_phi K eps_dot_kk (as in Bui et al. 2008); without K the two
//     numerator terms do not even have the same units.
//   - Eq. (3.28) (equivalent plastic strain) is printed without squares; see
//     equivalent_plastic_strain_rate below.
//   - Eqs. (4.53)-(4.54) shift only sigma_xx and sigma_yy; in plane strain and 3D sigma_zz is shifted
//     too, otherwise I1 does not reach the apex value k_c / alpha_phi the shift is meant to give.
//   - Eqs. (4.57)-(4.60) are written for the plane-strain components; in 3D the yz and xz components
//     are scaled like xy.

#include <spsph/core/Math.hpp>
#include <spsph/core/SymTensor.hpp>
#include <spsph/core/Types.hpp>
#include <spsph/core/materials/LinearElastic.hpp>

#include <limits>

namespace spsph {

namespace material_detail {

// Trigonometric functions for host and device, in the style of spsph::math (the global C functions
// have CUDA device overloads).
KOKKOS_INLINE_FUNCTION double sin(double x) { return ::sin(x); }
KOKKOS_INLINE_FUNCTION double tan(double x) { return ::tan(x); }

/// Equivalent (deviatoric) plastic strain rate: the corrected Eq. (3.28),
/// eps_bar_dot = sqrt(2/3 e_dot^p : e_dot^p) with e_dot^p the deviator of the plastic strain rate
/// tensor (tensor shear components). The thesis prints (1/sqrt3) sqrt(2(e_xx + e_yy + e_zz) + e_xy)
/// without the squares; with them, and e_xy read as the engineering shear gamma_xy = 2 e_xy, it is
/// exactly this expression. The thesis calls the quantity the deviatoric plastic strain, so the
/// deviator is used; the volumetric part only exists for psi > 0 (the thesis uses psi = 0).
KOKKOS_INLINE_FUNCTION Real equivalent_plastic_strain_rate(const SymTensor& plastic_strain_rate) {
  const SymTensor e = plastic_strain_rate.deviator();
  return math::sqrt(Real(2) / 3 * e.contract(e));
}

}  // namespace material_detail

struct DruckerPrager {
  LinearElastic elastic;
  Real cohesion = 0;         ///< c_oh [Pa]
  Real friction_angle = 0;   ///< phi [rad]
  Real dilatancy_angle = 0;  ///< psi [rad]; the thesis uses 0 (Section 3.3.2)
  /// A stress counts as on the yield surface when f >= -surface_tolerance * (sqrt(J2) + alpha_phi|I1|
  /// + k_c): rounding after the stress return leaves |f| at that level, and such a stress must still
  /// flow plastically rather than drift off the surface elastically.
  Real surface_tolerance = 1e-8;
  /// tan(phi), sin(psi) and the cone's alpha_phi, k_c memoised by prepare() together with the
  /// angle and cohesion they came from: the stage loops would call tan per node and stage (6 % of a
  /// Standard SPH collapse step), and a square root and two divisions for the cone three times per
  /// node and stage (the stress rate, tension cracking, scaling back). A value changed after
  /// prepare() no longer matches and is evaluated afresh, so the memo cannot go stale.
  Real prepared_friction_angle = std::numeric_limits<Real>::quiet_NaN(), prepared_tan_phi = 0;
  Real prepared_dilatancy_angle = std::numeric_limits<Real>::quiet_NaN(), prepared_sin_psi = 0;
  Real prepared_cohesion = std::numeric_limits<Real>::quiet_NaN(), prepared_alpha_phi = 0, prepared_k_c = 0;

  /// Host: memoise tan(phi), sin(psi) and the cone (the solver calls this once after set-up).
  void prepare() {
    prepared_friction_angle = friction_angle;
    prepared_tan_phi = material_detail::tan(friction_angle);
    prepared_dilatancy_angle = dilatancy_angle;
    prepared_sin_psi = material_detail::sin(dilatancy_angle);
    const Cone c = evaluate_cone();
    prepared_cohesion = cohesion;
    prepared_alpha_phi = c.alpha_phi, prepared_k_c = c.k_c;
  }
  KOKKOS_INLINE_FUNCTION Real tan_phi() const {
    return friction_angle == prepared_friction_angle ? prepared_tan_phi : material_detail::tan(friction_angle);
  }
  KOKKOS_INLINE_FUNCTION Real sin_psi() const {
    return dilatancy_angle == prepared_dilatancy_angle ? prepared_sin_psi : material_detail::sin(dilatancy_angle);
  }

  /// Host only.
  void validate() const {
    elastic.validate();
    material_detail::require(cohesion >= 0, "cohesion", ">= 0 Pa", cohesion);
    material_detail::require(friction_angle >= 0 && friction_angle < math::pi / 2, "friction_angle", "in [0, pi/2) rad",
                             friction_angle);
    material_detail::require(dilatancy_angle >= 0 && dilatancy_angle <= friction_angle, "dilatancy_angle",
                             "in [0, friction_angle] rad", dilatancy_angle);
    material_detail::require(surface_tolerance >= 0 && surface_tolerance < 1, "surface_tolerance", "in [0, 1)",
                             surface_tolerance);
  }

  KOKKOS_INLINE_FUNCTION Real shear_modulus() const { return elastic.shear_modulus(); }
  KOKKOS_INLINE_FUNCTION Real bulk_modulus() const { return elastic.bulk_modulus(); }
  KOKKOS_INLINE_FUNCTION Real lame_lambda() const { return elastic.lame_lambda(); }
  KOKKOS_INLINE_FUNCTION Real sound_speed(Real density) const { return elastic.sound_speed(density); }
  KOKKOS_INLINE_FUNCTION SymTensor elastic_stress_rate(const SymTensor& strain_rate) const {
    return elastic.elastic_stress_rate(strain_rate);
  }
  KOKKOS_INLINE_FUNCTION Real uniaxial_stress_rate(Real strain_rate_xx) const {
    return elastic.uniaxial_stress_rate(strain_rate_xx);
  }

  /// alpha_phi and k_c [Pa] of Eq. (3.26), from one tan(phi) (the stage loops call this per
  /// stress-point and per stage).
  struct Cone {
    Real alpha_phi, k_c;
  };
  KOKKOS_INLINE_FUNCTION Cone cone() const {
    if (friction_angle == prepared_friction_angle && cohesion == prepared_cohesion)
      return {prepared_alpha_phi, prepared_k_c};
    return evaluate_cone();
  }
  KOKKOS_INLINE_FUNCTION Cone evaluate_cone() const {
    const Real t = tan_phi();
    const Real root = math::sqrt(9 + 12 * t * t);
    return {t / root, 3 * cohesion / root};
  }
  KOKKOS_INLINE_FUNCTION Real alpha_phi() const { return cone().alpha_phi; }
  KOKKOS_INLINE_FUNCTION Real k_c() const { return cone().k_c; }
  /// f of Eq. (3.25) [Pa]; f <= 0 is admissible.
  KOKKOS_INLINE_FUNCTION Real yield_function(const SymTensor& stress) const {
    const Cone c = cone();
    return math::sqrt(stress.j2()) + c.alpha_phi * stress.trace() - c.k_c;
  }

  /// Eqs. (3.35)-(3.36). The plastic term acts only on the yield surface (f >= -tolerance, which
  /// includes a stress slightly outside it) and under loading, lambda_dot > 0 (Eq. (3.30)); the
  /// numerator of (3.36) is df/dsigma : D^e : eps_dot and its denominator is positive, so
  /// lambda_dot > 0 is exactly "the elastic trial rate points out of the surface". At the apex
  /// (J2 = 0) the deviatoric flow direction s / sqrt(J2) is undefined and taken as zero.
  /// plastic_strain_rate is the equivalent plastic strain rate of the corrected Eq. (3.28) for the
  /// flow rule eps_dot^p = lambda_dot dg/dsigma, Eq. (3.23): lambda_dot / sqrt(3).
  KOKKOS_INLINE_FUNCTION SymTensor stress_rate(const SymTensor& strain_rate, const SymTensor& stress,
                                               Real /*plastic_strain*/, Real /*time*/,
                                               Real& plastic_strain_rate) const {
    plastic_strain_rate = 0;
    SymTensor rate = elastic.elastic_stress_rate(strain_rate);

    const Cone c = cone();
    const Real a = c.alpha_phi, kc = c.k_c;
    const SymTensor s = stress.deviator();
    const Real sqrt_j2 = math::sqrt(Real(0.5) * s.contract(s));
    const Real i1 = stress.trace();
    const Real f = sqrt_j2 + a * i1 - kc;
    const Real scale = sqrt_j2 + a * math::abs(i1) + kc;
    if (f < -surface_tolerance * scale) return rate;  // inside the cone: elastic

    const Real g_mod = elastic.shear_modulus();
    const Real k_mod = elastic.bulk_modulus();
    const Real sin_psi = this->sin_psi();
    // G / sqrt(J2), zero at the apex.
    const Real g_over_sqrt_j2 = sqrt_j2 > 0 ? g_mod / sqrt_j2 : Real(0);
    // Eq. (3.36) with the K restored in the first term. s : eps_dot = s : e_dot since tr(s) = 0.
    const Real numerator = 3 * a * k_mod * strain_rate.trace() + g_over_sqrt_j2 * s.contract(strain_rate);
    const Real denominator = 27 * a * k_mod * sin_psi + g_mod;
    if (!(numerator > 0)) return rate;  // unloading or neutral loading: elastic (Eq. (3.30))
    const Real lambda_dot = numerator / denominator;

    // Eq. (3.35) (corrected): minus lambda_dot (9 K sin(psi) I + (G / sqrt(J2)) s).
    rate -= (lambda_dot * g_over_sqrt_j2) * s;
    const Real volumetric = lambda_dot * 9 * k_mod * sin_psi;
    rate.xx -= volumetric;
    rate.yy -= volumetric;
    rate.zz -= volumetric;

    // eps_dot^p = lambda_dot dg/dsigma = lambda_dot (s / (2 sqrt(J2)) + 3 sin(psi) I), Eq. (3.23).
    if (sqrt_j2 > 0) {
      plastic_strain_rate = material_detail::equivalent_plastic_strain_rate((lambda_dot / (2 * sqrt_j2)) * s);
    }
    return rate;
  }

  /// Tension cracking, Eqs. (4.52)-(4.54): if -alpha_phi I1 + k_c < 0 the stress is beyond the apex
  /// of the cone, and the normal components are shifted by -(I1 - k_c / alpha_phi) / 3 so that
  /// I1 = k_c / alpha_phi; the deviator is unchanged. sigma_zz is shifted too (erratum, see top).
  /// With phi = 0 the cone has no apex and nothing happens.
  KOKKOS_INLINE_FUNCTION SymTensor tension_cracking(const SymTensor& stress) const {
    const Cone c = cone();
    const Real a = c.alpha_phi, kc = c.k_c;
    const Real i1 = stress.trace();
    if (!(a > 0) || !(-a * i1 + kc < 0)) return stress;
    const Real shift = (i1 - kc / a) / 3;
    SymTensor corrected = stress;
    corrected.xx -= shift;
    corrected.yy -= shift;
    corrected.zz -= shift;
    return corrected;
  }

  /// Scaling back, Eqs. (4.55)-(4.60): if -alpha_phi I1 + k_c < sqrt(J2) the deviator is scaled by
  /// r_sigma = (-alpha_phi I1 + k_c) / sqrt(J2), which puts the stress on f = 0 at the same I1. r is
  /// clamped at 0 so that a stress a rounding error beyond the apex goes to the apex.
  KOKKOS_INLINE_FUNCTION SymTensor scale_back(const SymTensor& stress) const {
    const Cone c = cone();
    const Real radius = -c.alpha_phi * stress.trace() + c.k_c;  // sqrt(J2) allowed at this I1
    const SymTensor s = stress.deviator();
    const Real sqrt_j2 = math::sqrt(Real(0.5) * s.contract(s));
    if (!(radius < sqrt_j2) || !(sqrt_j2 > 0)) return stress;  // inside, or no deviator to scale
    const Real r_sigma = math::max(radius, Real(0)) / sqrt_j2;
    const Real p = stress.mean();
    SymTensor corrected = r_sigma * s;  // Eq. (4.60) for the shear components
    corrected.xx += p;                  // Eqs. (4.57)-(4.59)
    corrected.yy += p;
    corrected.zz += p;
    return corrected;
  }

  /// Section 4.3.1: tension cracking first, then scaling back. A stress beyond the apex therefore
  /// ends at the apex itself, (k_c / (3 alpha_phi)) I. Admissible stresses are returned unchanged.
  KOKKOS_INLINE_FUNCTION SymTensor return_to_yield_surface(const SymTensor& stress, Real /*plastic_strain*/,
                                                           Real /*time*/) const {
    return scale_back(tension_cracking(stress));
  }
};

}  // namespace spsph
