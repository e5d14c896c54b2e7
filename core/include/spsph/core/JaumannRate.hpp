#pragma once
// Jaumann (co-rotational) stress-rate term, Eqs. (3.56), (4.39)-(4.40):
//
//   sigma~_ab = sigma_ac w_bc + sigma_bc w_ac,   w_ab = (du_a/dx_b - du_b/dx_a) / 2
//
// In plane strain this is exactly (4.39): (2 s_xy w_xy, 2 s_xy w_yx, s_xx w_yx + s_yy w_xy, 0).

#include <spsph/core/SymTensor.hpp>

namespace spsph {

/// `grad` is the velocity gradient, grad[a][b] = du_a/dx_b, in Dim dimensions (missing rows and
/// columns are zero).
template <int Dim>
KOKKOS_INLINE_FUNCTION SymTensor jaumann_rate(const SymTensor& s, const Real (&grad)[Dim][Dim]) {
  Real w[3][3] = {};
  for (int a = 0; a < Dim; ++a)
    for (int b = 0; b < Dim; ++b) w[a][b] = Real(0.5) * (grad[a][b] - grad[b][a]);
  const Real m[3][3] = {{s.xx, s.xy, s.xz}, {s.xy, s.yy, s.yz}, {s.xz, s.yz, s.zz}};
  Real r[3][3] = {};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int c = 0; c < 3; ++c) r[a][b] += m[a][c] * w[b][c] + m[b][c] * w[a][c];
  SymTensor out;
  out.xx = r[0][0];
  out.yy = r[1][1];
  out.zz = r[2][2];
  out.xy = r[0][1];
  out.yz = r[1][2];
  out.xz = r[0][2];
  return out;
}

/// Strain rate, the symmetric part of the velocity gradient (zero out of plane in 1D/2D).
template <int Dim>
KOKKOS_INLINE_FUNCTION SymTensor strain_rate_from_gradient(const Real (&grad)[Dim][Dim]) {
  SymTensor e;
  e.xx = grad[0][0];
  if constexpr (Dim >= 2) {
    e.yy = grad[1][1];
    e.xy = Real(0.5) * (grad[0][1] + grad[1][0]);
  }
  if constexpr (Dim == 3) {
    e.zz = grad[2][2];
    e.yz = Real(0.5) * (grad[1][2] + grad[2][1]);
    e.xz = Real(0.5) * (grad[0][2] + grad[2][0]);
  }
  return e;
}

}  // namespace spsph
