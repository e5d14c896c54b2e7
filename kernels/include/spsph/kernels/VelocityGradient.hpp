#pragma once
// Velocity gradient by the difference form of the SPH gradient, Eq. (4.18):
//
//   (grad u)_i[a][b] = sum_j (m_j / rho_j) (u_j[a] - u_i[a]) dW_ij/dx_i[b]
//
// which vanishes for a uniform field. In Stress-Particle SPH the targets are stress-points (u_i is
// the velocity interpolated onto them) and the sources are nodes; in Standard SPH both are nodes.
// With a CSPM correction (CspmCorrection.hpp) the kernel gradient is corrected per target, which
// makes the gradient of a linear field exact, also at boundaries.

#include <spsph/core/Types.hpp>
#include <spsph/kernels/CspmCorrection.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/ShepardInterpolation.hpp>

namespace spsph {

/// Adds neighbour j's term: grad[a][b] += V_j (u_j - u_i)[a] dW[b], with dW possibly CSPM-corrected.
template <int Dim>
KOKKOS_INLINE_FUNCTION void accumulate_velocity_gradient_pair(Real volume_j, const Vec<Dim>& uji, const Vec<Dim>& dw,
                                                              Real (&grad)[Dim][Dim]) {
  for (int a = 0; a < Dim; ++a) {
    const Real du = volume_j * uji[a];
    for (int b = 0; b < Dim; ++b) grad[a][b] += du * dw[b];
  }
}

}  // namespace spsph
