#pragma once
// What a coupling between phases (SoilWaterCoupling.hpp) sees of a phase's nodes during an RK4
// stage: positions (fixed within a step), the stage velocity and density it reads, and the rate of
// the velocity it adds its terms to (after the phase's own rates, before the stage update).

#include <spsph/core/Types.hpp>

namespace spsph {

template <int Dim, class MemorySpace>
struct PhaseStage {
  VectorField<Dim, MemorySpace> position, velocity;
  ScalarField<MemorySpace> mass, density;
  VectorField<Dim, MemorySpace> acceleration;  // du/dt of the stage, accumulated into
};

}  // namespace spsph
