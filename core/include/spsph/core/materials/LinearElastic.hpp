#pragma once
// Isotropic linear elasticity (generalised Hooke's law, thesis Eqs. (3.20)-(3.22), (3.48), (3.57)).
//
// Every model in spsph/core/materials has the same interface, so the stress-point update can be
// written once for all of them:
//   stress_rate(strain_rate, stress, plastic_strain, time, plastic_strain_rate)
//       the constitutive part of Eq. (3.53), D^e : eps_dot - g^{eps_p}; the Jaumann rotation terms
//       are added by the solver. Also returns the rate of the equivalent plastic strain.
//   return_to_yield_surface(stress, plastic_strain, time)
//       the correction applied after each RK4 stage (Section 4.3.1); the identity here.
//
// Conventions: 3D tensors, tension positive, SI units. Plane strain is the strain rate with
// zz = yz = xz = 0 (sigma_zz still evolves). The strain rate's off-diagonal entries are the tensor
// components eps_xy = (du/dy + dv/dx) / 2, i.e. half the engineering shear strain rate that the
// vector form (3.58) multiplies by the (1 - 2 nu) / 2 entry of Eq. (3.57).

#include <spsph/core/Math.hpp>
#include <spsph/core/SymTensor.hpp>
#include <spsph/core/Types.hpp>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace spsph {

namespace material_detail {

/// Host only: throws std::invalid_argument("<name> must be <requirement> (got <value>)") unless ok.
inline void require(bool ok, const char* name, const char* requirement, Real value) {
  if (ok) return;
  std::ostringstream message;
  message << name << " must be " << requirement << " (got " << value << ")";
  throw std::invalid_argument(message.str());
}

}  // namespace material_detail

struct LinearElastic {
  Real young_modulus = 0;  ///< E [Pa]
  Real poisson_ratio = 0;  ///< nu [-]

  /// Host only. Written so that NaN fails too.
  void validate() const {
    material_detail::require(young_modulus > 0 && std::isfinite(young_modulus), "young_modulus", "> 0 Pa and finite",
                             young_modulus);
    material_detail::require(poisson_ratio > -1 && poisson_ratio < 0.5, "poisson_ratio", "in (-1, 0.5)", poisson_ratio);
  }

  /// G = E / (2 (1 + nu)), below Eq. (3.22).
  KOKKOS_INLINE_FUNCTION Real shear_modulus() const { return young_modulus / (2 * (1 + poisson_ratio)); }
  /// K = E / (3 (1 - 2 nu)), below Eq. (3.29).
  KOKKOS_INLINE_FUNCTION Real bulk_modulus() const { return young_modulus / (3 * (1 - 2 * poisson_ratio)); }
  /// lambda = E nu / ((1 + nu)(1 - 2 nu)) = K - 2G/3.
  KOKKOS_INLINE_FUNCTION Real lame_lambda() const {
    return young_modulus * poisson_ratio / ((1 + poisson_ratio) * (1 - 2 * poisson_ratio));
  }

  /// The material speed of sound c of the Courant condition, Eq. (4.117), and of the artificial
  /// viscosity, Eq. (4.72): c = sqrt(E / rho). This is the value the thesis uses wherever it states
  /// one: c_s = sqrt(E/rho) = 200 m/s for E = 8e7 Pa, rho = 2000 (thesis Section 5.4), and
  /// c_s = 5053.02 m/s for the steel bar, E = 200 GPa, rho = 7833 (Section 5.2). (The plane-strain
  /// P-wave speed sqrt((K + 4G/3) / rho) is larger, 232 m/s for nu = 0.3; cases that quote a
  /// different c, e.g. c = 600 m/s for Bui's AV, set it explicitly.)
  KOKKOS_INLINE_FUNCTION Real sound_speed(Real density) const { return math::sqrt(young_modulus / density); }

  /// D^e : eps_dot = 2 G eps_dot + lambda tr(eps_dot) I, Eqs. (3.20) and (3.48). With
  /// eps_zz = eps_xz = eps_yz = 0 this is the plane-strain matrix of Eq. (3.57) with the corrected
  /// prefactor E / ((1 + nu)(1 - 2 nu)) (the thesis prints E / ((1 + nu)(1 - nu))).
  KOKKOS_INLINE_FUNCTION SymTensor elastic_stress_rate(const SymTensor& strain_rate) const {
    const Real two_g = 2 * shear_modulus();
    SymTensor rate = two_g * strain_rate;
    const Real volumetric = lame_lambda() * strain_rate.trace();
    rate.xx += volumetric;
    rate.yy += volumetric;
    rate.zz += volumetric;
    return rate;
  }

  /// Uniaxial stress (1D bar): sigma_dot_xx = E eps_dot_xx.
  KOKKOS_INLINE_FUNCTION Real uniaxial_stress_rate(Real strain_rate_xx) const { return young_modulus * strain_rate_xx; }

  /// Eq. (3.53) without the Jaumann terms and with g^{eps_p} = 0.
  KOKKOS_INLINE_FUNCTION SymTensor stress_rate(const SymTensor& strain_rate, const SymTensor& /*stress*/,
                                               Real /*plastic_strain*/, Real /*time*/,
                                               Real& plastic_strain_rate) const {
    plastic_strain_rate = 0;
    return elastic_stress_rate(strain_rate);
  }

  /// No admissibility limit on an elastic stress: the identity.
  KOKKOS_INLINE_FUNCTION SymTensor return_to_yield_surface(const SymTensor& stress, Real /*plastic_strain*/,
                                                           Real /*time*/) const {
    return stress;
  }
};

}  // namespace spsph
