#pragma once
// Node <-> stress-point interpolation by plain averaging (the "Average" method, Eqs. (4.123)-(4.124)):
//
//   f(x_i) = (1 / N_i) sum_j f_j
//
// over the N_i source neighbours j of target i inside its domain of influence, i.e. those with
// W(r_ij) > 0 (r_ij below the kernel's support radius; pairs the neighbour list holds at or beyond
// it, e.g. at exactly r = radius or from a list built with a skin, are skipped). No distance
// weighting: the thesis calls it the least accurate of the methods (Section 4.8.1). It reproduces constant
// fields exactly, linear fields only where the neighbours' centroid coincides with the target.
// Same signature as shepard_interpolate so the methods are interchangeable; source mass and
// density are not used. A target with no neighbour gets zero.

#include <spsph/core/Types.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/ShepardInterpolation.hpp>

#include <stdexcept>

namespace spsph {

/// Averages every component of source_field (one row per source particle) onto the targets.
template <class ExecSpace, int Dim, class MemorySpace, class Kernel>
void average_interpolate(const ExecSpace& exec, const NeighbourList<MemorySpace>& list,
                         const VectorField<Dim, MemorySpace>& target_position,
                         const nondeduced_t<VectorField<Dim, MemorySpace>>& source_position,
                         const nondeduced_t<ScalarField<MemorySpace>>& /*source_mass*/,
                         const nondeduced_t<ScalarField<MemorySpace>>& /*source_density*/, const Kernel& kernel,
                         const nondeduced_t<ConstMultiField<MemorySpace>>& source_field,
                         const nondeduced_t<MultiField<MemorySpace>>& target_field) {
  check_interpolation_fields("average_interpolate", list, target_position, source_field, target_field);
  const int ncomp = static_cast<int>(source_field.extent(1));
  Kokkos::parallel_for(
      "spsph::average_interpolate", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()),
      KOKKOS_LAMBDA(const int i) {
        int count = 0;
        Real sum[max_interpolated_components] = {};
        for (int k = list.begin(i); k < list.end(i); ++k) {
          const int j = list.neighbour(k);
          const auto pair = pair_geometry<Dim>(target_position, i, source_position, j);
          if (!(kernel.value(pair.r) > 0)) continue;  // outside the domain of influence
          ++count;
          for (int c = 0; c < ncomp; ++c) sum[c] += source_field(j, c);
        }
        const Real inv = count > 0 ? Real(1) / count : Real(0);
        for (int c = 0; c < ncomp; ++c) target_field(i, c) = sum[c] * inv;
      });
}

}  // namespace spsph
