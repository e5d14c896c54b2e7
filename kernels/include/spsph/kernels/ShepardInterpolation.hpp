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

namespace detail {

/// W_ij of list entry k (target i, source j), evaluated from the positions...
template <int Dim, class MemorySpace, class Kernel>
struct KernelPairValues {
  VectorField<Dim, MemorySpace> target_position, source_position;
  Kernel kernel;
  KOKKOS_INLINE_FUNCTION Real operator()(int i, int /*k*/, int j) const {
    return kernel.value(pair_geometry<Dim>(target_position, i, source_position, j).r);
  }
};

/// ... or read from update_pair_kernel_values' array: bitwise the same value.
template <class MemorySpace>
struct CachedPairValues {
  Kokkos::View<const Real*, MemorySpace> w;
  KOKKOS_INLINE_FUNCTION Real operator()(int /*i*/, int k, int /*j*/) const { return w(k); }
};

template <class ExecSpace, class MemorySpace, class PairValues>
void shepard_loop(const ExecSpace& exec, const NeighbourList<MemorySpace>& list, const PairValues& pair_value,
                  const ScalarField<MemorySpace>& source_mass, const ScalarField<MemorySpace>& source_density,
                  const ConstMultiField<MemorySpace>& source_field, const MultiField<MemorySpace>& target_field) {
  const int ncomp = static_cast<int>(source_field.extent(1));
  Kokkos::parallel_for(
      "spsph::shepard_interpolate", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()),
      KOKKOS_LAMBDA(const int i) {
        Real weight_sum = 0;
        Real sum[max_interpolated_components] = {};
        for (int k = list.begin(i); k < list.end(i); ++k) {
          const int j = list.neighbour(k);
          const Real w = source_mass(j) / source_density(j) * pair_value(i, k, j);
          weight_sum += w;
          for (int c = 0; c < ncomp; ++c) sum[c] += w * source_field(j, c);
        }
        const Real inv = weight_sum > 0 ? 1 / weight_sum : Real(0);
        for (int c = 0; c < ncomp; ++c) target_field(i, c) = sum[c] * inv;
      });
}

}  // namespace detail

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
  detail::shepard_loop(exec, list,
                       detail::KernelPairValues<Dim, MemorySpace, Kernel>{target_position, source_position, kernel},
                       source_mass, source_density, source_field, target_field);
}

/// W_ij of every entry of `list` (sized to its pairs), for the form below: where the same list is
/// interpolated over several times at unchanged positions (the soil-water coupling: 2 to 4 times
/// per RK4 stage, 8 to 16 per step), the square root and the kernel are then paid once per step.
template <class ExecSpace, int Dim, class MemorySpace, class Kernel>
void update_pair_kernel_values(const ExecSpace& exec, const NeighbourList<MemorySpace>& list,
                               const VectorField<Dim, MemorySpace>& target_position,
                               const nondeduced_t<VectorField<Dim, MemorySpace>>& source_position, const Kernel& kernel,
                               Kokkos::View<Real*, MemorySpace>& values) {
  if (values.extent(0) < list.capacity())
    values = Kokkos::View<Real*, MemorySpace>(
        Kokkos::view_alloc("spsph::pair_kernel_values", Kokkos::WithoutInitializing), list.capacity());
  const auto w = values;
  const detail::KernelPairValues<Dim, MemorySpace, Kernel> value{target_position, source_position, kernel};
  Kokkos::parallel_for(
      "spsph::pair_kernel_values", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()),
      KOKKOS_LAMBDA(const int i) {
        for (int k = list.begin(i); k < list.end(i); ++k) w(k) = value(i, k, list.neighbour(k));
      });
}

/// shepard_interpolate with W_ij from update_pair_kernel_values (filled for `list` at the current
/// positions): bitwise the same result.
template <class ExecSpace, class MemorySpace>
void shepard_interpolate(const ExecSpace& exec, const NeighbourList<MemorySpace>& list,
                         const Kokkos::View<Real*, MemorySpace>& pair_values,
                         const nondeduced_t<ScalarField<MemorySpace>>& source_mass,
                         const nondeduced_t<ScalarField<MemorySpace>>& source_density,
                         const nondeduced_t<ConstMultiField<MemorySpace>>& source_field,
                         const nondeduced_t<MultiField<MemorySpace>>& target_field) {
  check_interpolation_fields("shepard_interpolate", list, target_field, source_field, target_field);
  if (pair_values.extent(0) < list.num_pairs())
    throw std::invalid_argument("shepard_interpolate: pair_values was not filled for this list");
  detail::shepard_loop(exec, list, detail::CachedPairValues<MemorySpace>{pair_values}, source_mass, source_density,
                       source_field, target_field);
}

}  // namespace spsph
