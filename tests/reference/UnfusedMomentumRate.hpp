#pragma once
// Test reference: the node acceleration of Eq. (4.37) + AV + body force + damping as its own pass
// over the pairs, evaluating the kernel gradient per pair. The solver uses the fused loops
// (kernels/StandardSphRates.hpp, StressParticleStage.hpp); tests check those against this.

#include <spsph/kernels/MomentumRate.hpp>

namespace spsph {

template <class ExecSpace, int Dim, class MemorySpace, class Kernel, class StressView>
void compute_momentum_rate(const ExecSpace& exec, const NeighbourList<MemorySpace>& list,
                           const VectorField<Dim, MemorySpace>& position,
                           const nondeduced_t<VectorField<Dim, MemorySpace>>& velocity,
                           const nondeduced_t<ScalarField<MemorySpace>>& mass,
                           const nondeduced_t<ScalarField<MemorySpace>>& density, const StressView& stress,
                           const Kernel& kernel, const MomentumParameters<Dim>& params,
                           const nondeduced_t<TensorField<Dim, MemorySpace>>& cspm_correction,
                           const nondeduced_t<VectorField<Dim, MemorySpace>>& acceleration) {
  Kokkos::parallel_for(
      "spsph::momentum_rate", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()), KOKKOS_LAMBDA(const int i) {
        Real si[Dim][Dim], sj[Dim][Dim];
        load_stress_matrix<Dim>(stress, i, si);
        Real acc[Dim] = {};
        for (int k = list.begin(i); k < list.end(i); ++k) {
          const int j = list.neighbour(k);
          if (j == i) continue;
          const auto pair = pair_geometry<Dim>(position, i, position, j);
          const auto dw = kernel.gradient(pair.xij, pair.r);
          Vec<Dim> uij;
          for (int d = 0; d < Dim; ++d) uij[d] = velocity(i, d) - velocity(j, d);
          load_stress_matrix<Dim>(stress, j, sj);
          accumulate_momentum_pair<Dim>(params, si, sj, density(i), density(j), mass(j), uij, pair.xij, pair.r * pair.r,
                                        dw, corrected_gradient<Dim>(dw, cspm_correction, i), acc);
        }
        finish_acceleration<Dim>(params, velocity, i, acc);
        for (int a = 0; a < Dim; ++a) acceleration(i, a) = acc[a];
      });
}

}  // namespace spsph
