#pragma once
// Test reference: the three node <-> stress-point interpolations applied directly (kernel values
// evaluated per pair), selected by InterpolationMethod. The solver applies precomputed weights
// (kernels/InterpolationWeights.hpp); tests check those against these.

#include <spsph/core/Types.hpp>
#include <spsph/kernels/AverageInterpolation.hpp>
#include <spsph/kernels/InterpolationMethod.hpp>
#include <spsph/kernels/MlsInterpolation.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/ShepardInterpolation.hpp>

#include <stdexcept>

namespace spsph {

/// Interpolates every component of source_field onto the targets with `method`.
template <class ExecSpace, int Dim, class MemorySpace, class Kernel>
void interpolate(const ExecSpace& exec, InterpolationMethod method, const NeighbourList<MemorySpace>& list,
                 const VectorField<Dim, MemorySpace>& target_position,
                 const nondeduced_t<VectorField<Dim, MemorySpace>>& source_position,
                 const nondeduced_t<ScalarField<MemorySpace>>& source_mass,
                 const nondeduced_t<ScalarField<MemorySpace>>& source_density, const Kernel& kernel,
                 const nondeduced_t<ConstMultiField<MemorySpace>>& source_field,
                 const nondeduced_t<MultiField<MemorySpace>>& target_field) {
  switch (method) {
    case InterpolationMethod::Average:
      average_interpolate(exec, list, target_position, source_position, source_mass, source_density, kernel,
                          source_field, target_field);
      return;
    case InterpolationMethod::Shepard:
      shepard_interpolate(exec, list, target_position, source_position, source_mass, source_density, kernel,
                          source_field, target_field);
      return;
    case InterpolationMethod::Mls:
      mls_interpolate(exec, list, target_position, source_position, source_mass, source_density, kernel, source_field,
                      target_field);
      return;
  }
  throw std::invalid_argument("interpolate: unknown interpolation method");
}

}  // namespace spsph
