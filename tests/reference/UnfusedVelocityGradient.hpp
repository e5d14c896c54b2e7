#pragma once
// Test (and benchmark) reference: the velocity gradient of Eq. (4.18) as its own pass over the
// pairs, evaluating the kernel gradient per pair. The solver uses the fused loops
// (kernels/StandardSphRates.hpp, StressParticleStage.hpp); tests check those against this.

#include <spsph/kernels/VelocityGradient.hpp>

namespace spsph {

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
