#pragma once
// SPH interpolation with Shepard normalisation ("SPH-CSPM" interpolation, Eqs. (4.125)-(4.126)):
//
//   f(x_i) = sum_j (m_j / rho_j) f_j W_ij / sum_j (m_j / rho_j) W_ij
//
// over the source neighbours j of target i. Used to carry velocity node -> stress-point and stress
// stress-point -> node in Stress-Particle SPH. It reproduces constant fields exactly and linear
// fields wherever the kernel-weighted first moment vanishes (e.g. the interior of a lattice).

#include <spsph/core/Types.hpp>
#include <spsph/kernels/NeighbourList.hpp>

#include <stdexcept>
#include <string>

namespace spsph {

template <class T>
struct nondeduced {
  using type = T;
};
template <class T>
using nondeduced_t = typename nondeduced<T>::type;

/// Largest number of components interpolated in one pass (3D stress has 6).
constexpr int max_interpolated_components = 9;

/// The size checks every interpolation kernel makes (`name` prefixes the message): equal component
/// counts within max_interpolated_components, and one target row per list target.
template <class List, class TargetPositions, class SourceField, class TargetField>
void check_interpolation_fields(const char* name, const List& list, const TargetPositions& target_position,
                                const SourceField& source_field, const TargetField& target_field) {
  const int ncomp = static_cast<int>(source_field.extent(1));
  if (ncomp > max_interpolated_components || static_cast<int>(target_field.extent(1)) != ncomp)
    throw std::invalid_argument(std::string(name) + ": component counts differ or exceed the maximum");
  if (target_field.extent(0) != list.num_targets() || target_position.extent(0) != list.num_targets())
    throw std::invalid_argument(std::string(name) + ": target sizes do not match the neighbour list");
}

/// Interpolates every component of source_field (one row per source particle) onto the targets.
/// A target with no neighbour (zero weight) gets zero.
template <class ExecSpace, int Dim, class MemorySpace, class Kernel>
void shepard_interpolate(const ExecSpace& exec, const NeighbourList<MemorySpace>& list,
                         const VectorField<Dim, MemorySpace>& target_position,
                         const nondeduced_t<VectorField<Dim, MemorySpace>>& source_position,
                         const nondeduced_t<ScalarField<MemorySpace>>& source_mass,
                         const nondeduced_t<ScalarField<MemorySpace>>& source_density, const Kernel& kernel,
                         const nondeduced_t<ConstMultiField<MemorySpace>>& source_field,
                         const nondeduced_t<MultiField<MemorySpace>>& target_field) {
  check_interpolation_fields("shepard_interpolate", list, target_position, source_field, target_field);
  const int ncomp = static_cast<int>(source_field.extent(1));
  Kokkos::parallel_for(
      "spsph::shepard_interpolate", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()),
      KOKKOS_LAMBDA(const int i) {
        Real weight_sum = 0;
        Real sum[max_interpolated_components] = {};
        for (int k = list.begin(i); k < list.end(i); ++k) {
          const int j = list.neighbour(k);
          const auto pair = pair_geometry<Dim>(target_position, i, source_position, j);
          const Real w = source_mass(j) / source_density(j) * kernel.value(pair.r);
          weight_sum += w;
          for (int c = 0; c < ncomp; ++c) sum[c] += w * source_field(j, c);
        }
        const Real inv = weight_sum > 0 ? 1 / weight_sum : Real(0);
        for (int c = 0; c < ncomp; ++c) target_field(i, c) = sum[c] * inv;
      });
}

}  // namespace spsph
