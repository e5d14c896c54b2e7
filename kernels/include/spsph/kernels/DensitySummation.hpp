#pragma once
// Density by kernel summation, rho_i = sum_j m_j W_ij (Liu & Liu 2003; the thesis's alternative to
// the continuity equation (4.27)). The neighbour list must include the particle itself.

#include <spsph/core/Types.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/ShepardInterpolation.hpp>

namespace spsph {

template <class ExecSpace, int Dim, class MemorySpace, class Kernel>
void compute_density_summation(const ExecSpace& exec, const NeighbourList<MemorySpace>& list,
                               const VectorField<Dim, MemorySpace>& target_position,
                               const nondeduced_t<VectorField<Dim, MemorySpace>>& source_position,
                               const nondeduced_t<ScalarField<MemorySpace>>& source_mass, const Kernel& kernel,
                               const nondeduced_t<ScalarField<MemorySpace>>& target_density) {
  Kokkos::parallel_for(
      "spsph::density_summation", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()),
      KOKKOS_LAMBDA(const int i) {
        Real rho = 0;
        for (int k = list.begin(i); k < list.end(i); ++k) {
          const int j = list.neighbour(k);
          rho += source_mass(j) * kernel.value(pair_geometry<Dim>(target_position, i, source_position, j).r);
        }
        target_density(i) = rho;
      });
}

}  // namespace spsph
