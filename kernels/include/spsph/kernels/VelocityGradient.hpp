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

template <class ExecSpace, int Dim, class MemorySpace, class Kernel>
void compute_velocity_gradient(const ExecSpace& exec, const NeighbourList<MemorySpace>& list,
                               const VectorField<Dim, MemorySpace>& target_position,
                               const nondeduced_t<VectorField<Dim, MemorySpace>>& target_velocity,
                               const nondeduced_t<VectorField<Dim, MemorySpace>>& source_position,
                               const nondeduced_t<VectorField<Dim, MemorySpace>>& source_velocity,
                               const nondeduced_t<ScalarField<MemorySpace>>& source_mass,
                               const nondeduced_t<ScalarField<MemorySpace>>& source_density, const Kernel& kernel,
                               const nondeduced_t<TensorField<Dim, MemorySpace>>& velocity_gradient,
                               const nondeduced_t<TensorField<Dim, MemorySpace>>& cspm_correction = {}) {
  Kokkos::parallel_for(
      "spsph::velocity_gradient", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()),
      KOKKOS_LAMBDA(const int i) {
        Real grad[Dim][Dim] = {};
        for (int k = list.begin(i); k < list.end(i); ++k) {
          const int j = list.neighbour(k);
          const auto pair = pair_geometry<Dim>(target_position, i, source_position, j);
          const auto dw = corrected_gradient<Dim>(kernel.gradient(pair.xij, pair.r), cspm_correction, i);
          Vec<Dim> uji;
          for (int a = 0; a < Dim; ++a) uji[a] = source_velocity(j, a) - target_velocity(i, a);
          accumulate_velocity_gradient_pair<Dim>(source_mass(j) / source_density(j), uji, dw, grad);
        }
        for (int a = 0; a < Dim; ++a)
          for (int b = 0; b < Dim; ++b) velocity_gradient(i, a, b) = grad[a][b];
      });
}

}  // namespace spsph
