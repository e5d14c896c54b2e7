#pragma once
// SPH smoothing kernels W(r, h) and their derivatives, usable on host and device.
//
// Both kernels have compact support 2h (kappa = 2) and are normalised so that the integral of W over
// R^Dim is one. Gradients follow Eq. (4.16): grad_i W_ij = (x_i - x_j)/r * dW/dr.

#include <spsph/core/Math.hpp>
#include <spsph/core/Types.hpp>

#include <stdexcept>
#include <string>

namespace spsph {

/// Cubic B-spline, Eq. (4.20). The thesis prints only the 2D factor 15/(7 pi h^2); the 1D (1/h) and
/// 3D (3/(2 pi h^3)) factors follow from the same polynomial (checked by quadrature in the tests).
template <int Dim>
struct CubicSplineKernel {
  static_assert(Dim >= 1 && Dim <= 3, "CubicSplineKernel: Dim must be 1, 2 or 3");
  static constexpr int dim = Dim;
  static constexpr Real support_factor = 2;

  Real h = 1;
  Real inv_h = 1;
  Real alpha = 1;  // normalisation alpha_d

  CubicSplineKernel() = default;
  KOKKOS_INLINE_FUNCTION explicit CubicSplineKernel(Real smoothing_length)
      : h(smoothing_length), inv_h(1 / smoothing_length), alpha(normalisation(smoothing_length)) {}

  KOKKOS_INLINE_FUNCTION static Real normalisation(Real hs) {
    if (Dim == 1) return 1 / hs;
    if (Dim == 2) return 15 / (7 * math::pi * hs * hs);
    return 3 / (2 * math::pi * hs * hs * hs);
  }

  KOKKOS_INLINE_FUNCTION Real support_radius() const { return support_factor * h; }

  /// W(r, h), Eq. (4.20).
  KOKKOS_INLINE_FUNCTION Real value(Real r) const {
    const Real q = r * inv_h;
    if (q < 1) return alpha * (Real(0.5) * q * q * q - q * q + Real(2) / 3);
    if (q < 2) return alpha * math::cube(2 - q) / 6;
    return 0;
  }

  /// dW/dr.
  KOKKOS_INLINE_FUNCTION Real derivative(Real r) const {
    const Real q = r * inv_h;
    if (q < 1) return alpha * inv_h * (Real(1.5) * q * q - 2 * q);
    if (q < 2) return -alpha * inv_h * Real(0.5) * math::square(2 - q);
    return 0;
  }

  /// grad_i W_ij for x_ij = x_i - x_j with |x_ij| = r, Eq. (4.16); zero at r = 0.
  KOKKOS_INLINE_FUNCTION Vec<Dim> gradient(const Vec<Dim>& xij, Real r) const {
    Vec<Dim> g;
    const Real f = r > 0 ? derivative(r) / r : Real(0);
    for (int d = 0; d < Dim; ++d) g[d] = f * xij[d];
    return g;
  }
};

/// Wendland C2 kernel (Wendland 1995), support 2h: in 2D/3D (1 - q/2)^4 (2q + 1) with 7/(4 pi h^2)
/// and 21/(16 pi h^3); in 1D the C2 function (1 - q/2)^3 (1.5 q + 1) with 5/(8 h).
template <int Dim>
struct WendlandC2Kernel {
  static_assert(Dim >= 1 && Dim <= 3, "WendlandC2Kernel: Dim must be 1, 2 or 3");
  static constexpr int dim = Dim;
  static constexpr Real support_factor = 2;

  Real h = 1;
  Real inv_h = 1;
  Real alpha = 1;

  WendlandC2Kernel() = default;
  KOKKOS_INLINE_FUNCTION explicit WendlandC2Kernel(Real smoothing_length)
      : h(smoothing_length), inv_h(1 / smoothing_length), alpha(normalisation(smoothing_length)) {}

  KOKKOS_INLINE_FUNCTION static Real normalisation(Real hs) {
    if (Dim == 1) return 5 / (8 * hs);
    if (Dim == 2) return 7 / (4 * math::pi * hs * hs);
    return 21 / (16 * math::pi * hs * hs * hs);
  }

  KOKKOS_INLINE_FUNCTION Real support_radius() const { return support_factor * h; }

  KOKKOS_INLINE_FUNCTION Real value(Real r) const {
    const Real q = r * inv_h;
    if (q >= 2) return 0;
    const Real s = 1 - Real(0.5) * q;
    if (Dim == 1) return alpha * math::cube(s) * (Real(1.5) * q + 1);
    return alpha * math::square(math::square(s)) * (2 * q + 1);
  }

  KOKKOS_INLINE_FUNCTION Real derivative(Real r) const {
    const Real q = r * inv_h;
    if (q >= 2) return 0;
    const Real s = 1 - Real(0.5) * q;
    if (Dim == 1) return -alpha * inv_h * 3 * q * math::square(s);
    return -alpha * inv_h * 5 * q * math::cube(s);
  }

  KOKKOS_INLINE_FUNCTION Vec<Dim> gradient(const Vec<Dim>& xij, Real r) const {
    Vec<Dim> g;
    const Real f = r > 0 ? derivative(r) / r : Real(0);
    for (int d = 0; d < Dim; ++d) g[d] = f * xij[d];
    return g;
  }
};

/// Kernel choice as it appears in case files.
enum class KernelType { CubicSpline, WendlandC2 };

inline KernelType parse_kernel_type(const std::string& name) {
  if (name == "cubic_spline") return KernelType::CubicSpline;
  if (name == "wendland_c2") return KernelType::WendlandC2;
  throw std::invalid_argument("unknown smoothing kernel '" + name + "' (expected 'cubic_spline' or 'wendland_c2')");
}

inline const char* to_string(KernelType type) {
  return type == KernelType::CubicSpline ? "cubic_spline" : "wendland_c2";
}

}  // namespace spsph
