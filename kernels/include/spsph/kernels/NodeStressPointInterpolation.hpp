#pragma once
// Choice of the node <-> stress-point interpolation of Stress-Particle SPH (thesis Section 4.8):
// Average, Eqs. (4.123)-(4.124); SPH-CSPM (Shepard), Eqs. (4.125)-(4.126), the thesis's choice; and
// linear MLS, Eqs. (4.127)-(4.137). All three take the same arguments, so `interpolate` only
// dispatches.

#include <spsph/core/Types.hpp>
#include <spsph/kernels/AverageInterpolation.hpp>
#include <spsph/kernels/MlsInterpolation.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/ShepardInterpolation.hpp>

#include <stdexcept>

namespace spsph {

enum class InterpolationMethod {
  Average,  // average_interpolate, Eqs. (4.123)-(4.124)
  Shepard,  // shepard_interpolate, Eqs. (4.125)-(4.126)
  Mls,      // mls_interpolate, Eqs. (4.127)-(4.137)
};

/// "average", "shepard", "mls".
inline const char* to_string(InterpolationMethod method) {
  switch (method) {
    case InterpolationMethod::Average:
      return "average";
    case InterpolationMethod::Shepard:
      return "shepard";
    case InterpolationMethod::Mls:
      return "mls";
  }
  throw std::invalid_argument("unknown interpolation method");
}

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
