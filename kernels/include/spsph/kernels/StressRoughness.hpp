#pragma once
// Roughness of a stress field carried by one particle set: the RMS deviation of the particles'
// values from a linear-MLS smoothing of the same values,
//
//   roughness = sqrt( (1/N) sum_j (f_j - f~(x_j))^2 ),   f~ = MLS fit over the neighbours of x_j
//
// with a smoothing kernel wider than the solver's (the driver uses the cubic spline with h = 1.5 dx,
// support 3 dx). Linear MLS reproduces linear fields exactly (MlsInterpolation.hpp), also at
// boundaries, so a smooth field such as the lithostatic sigma_yy = -rho g (H - y) scores ~0, while
// the checkerboard "zero-energy" patterns of Standard SPH (thesis Section 5.3.1, Figures 5.4-5.5) score
// their amplitude. It measures the elastic slope's "singularities" as one number (issue 4).
//
// Diagnostic, run once per output: the squared deviations are summed on the host in index order,
// so the result does not depend on the thread count.

#include <spsph/core/Types.hpp>
#include <spsph/kernels/MlsInterpolation.hpp>
#include <spsph/kernels/NeighbourList.hpp>

#include <cmath>

namespace spsph {

/// Roughness of component `component` of `field` (one row per particle at `position`).
template <class ExecSpace, int Dim, class MemorySpace, class Kernel, class FieldView>
Real stress_roughness(const ExecSpace& exec, const VectorField<Dim, MemorySpace>& position,
                      const nondeduced_t<ScalarField<MemorySpace>>& mass,
                      const nondeduced_t<ScalarField<MemorySpace>>& density, const FieldView& field, int component,
                      const Kernel& smoothing_kernel) {
  const std::size_t n = position.extent(0);
  if (n == 0) return 0;
  MultiField<MemorySpace> values("spsph::roughness.values", n, 1), smoothed("spsph::roughness.smoothed", n, 1);
  Kokkos::deep_copy(exec, Kokkos::subview(values, Kokkos::ALL, 0), Kokkos::subview(field, Kokkos::ALL, component));
  const auto list = find_neighbours(exec, position, position, smoothing_kernel.support_radius());
  mls_interpolate(exec, list, position, position, mass, density, smoothing_kernel, values, smoothed);
  exec.fence();
  const auto f = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), values);
  const auto g = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), smoothed);
  double sum = 0;
  for (std::size_t j = 0; j < n; ++j) sum += (f(j, 0) - g(j, 0)) * (f(j, 0) - g(j, 0));
  return std::sqrt(sum / static_cast<double>(n));
}

}  // namespace spsph
