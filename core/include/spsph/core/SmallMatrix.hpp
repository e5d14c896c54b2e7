#pragma once
// Inverse of a small (1x1, 2x2, 3x3) matrix on host or device, for the CSPM correction matrix
// A_i of Eq. (4.81).

#include <spsph/core/Math.hpp>
#include <spsph/core/Types.hpp>

namespace spsph {

/// Inverts m in place by the adjugate; returns false (and leaves the identity) when |det| is below
/// `tiny` relative to the matrix scale, e.g. for an isolated particle with no neighbours.
template <int Dim>
KOKKOS_INLINE_FUNCTION bool invert_small_matrix(Real (&m)[Dim][Dim], Real tiny = 1e-12) {
  Real scale = 0;
  for (int a = 0; a < Dim; ++a)
    for (int b = 0; b < Dim; ++b) scale = math::max(scale, math::abs(m[a][b]));
  Real inv[Dim][Dim];
  Real det = 0;
  if constexpr (Dim == 1) {
    det = m[0][0];
    inv[0][0] = 1;
  } else if constexpr (Dim == 2) {
    det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    inv[0][0] = m[1][1];
    inv[0][1] = -m[0][1];
    inv[1][0] = -m[1][0];
    inv[1][1] = m[0][0];
  } else {
    inv[0][0] = m[1][1] * m[2][2] - m[1][2] * m[2][1];
    inv[0][1] = m[0][2] * m[2][1] - m[0][1] * m[2][2];
    inv[0][2] = m[0][1] * m[1][2] - m[0][2] * m[1][1];
    inv[1][0] = m[1][2] * m[2][0] - m[1][0] * m[2][2];
    inv[1][1] = m[0][0] * m[2][2] - m[0][2] * m[2][0];
    inv[1][2] = m[0][2] * m[1][0] - m[0][0] * m[1][2];
    inv[2][0] = m[1][0] * m[2][1] - m[1][1] * m[2][0];
    inv[2][1] = m[0][1] * m[2][0] - m[0][0] * m[2][1];
    inv[2][2] = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    det = m[0][0] * inv[0][0] + m[0][1] * inv[1][0] + m[0][2] * inv[2][0];
  }
  Real scale_pow = 1;
  for (int d = 0; d < Dim; ++d) scale_pow *= scale;
  if (!(math::abs(det) > tiny * scale_pow) || scale == 0) {
    for (int a = 0; a < Dim; ++a)
      for (int b = 0; b < Dim; ++b) m[a][b] = a == b ? 1 : 0;
    return false;
  }
  for (int a = 0; a < Dim; ++a)
    for (int b = 0; b < Dim; ++b) m[a][b] = inv[a][b] / det;
  return true;
}

}  // namespace spsph
