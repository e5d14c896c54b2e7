#pragma once
// The views of a particle set that the fused stage loops read or write, bundled so a loop takes a
// few named sets instead of a dozen loose Views (and a second phase passes its own).

#include <spsph/core/Types.hpp>

namespace spsph {

/// A set's stage state as pair sums see it: velocity, mass and density of every particle.
template <int Dim, class MemorySpace>
struct MovingParticles {
  VectorField<Dim, MemorySpace> velocity;
  ScalarField<MemorySpace> mass, density;
};

/// Particles that carry a stress (the stress-points of Stress-Particle SPH): mass, density and the
/// stage stress (any rank-2 View of StressLayout components).
template <class StressView, class MemorySpace>
struct StressCarriers {
  ScalarField<MemorySpace> mass, density;
  StressView stress;
};

/// What a Standard SPH node loop writes: the acceleration and, when the View is not empty, the
/// velocity gradient (a caller that takes the stress rate in the same loop needs no copy of it).
template <int Dim, class MemorySpace>
struct NodeRates {
  TensorField<Dim, MemorySpace> velocity_gradient;
  VectorField<Dim, MemorySpace> acceleration;
};

/// The bundles above with their template arguments deduced (C++17 has no CTAD for aggregates).
template <int Dim, class MemorySpace>
MovingParticles<Dim, MemorySpace> moving_particles(const VectorField<Dim, MemorySpace>& velocity,
                                                   const ScalarField<MemorySpace>& mass,
                                                   const ScalarField<MemorySpace>& density) {
  return {velocity, mass, density};
}
template <class StressView, class MemorySpace>
StressCarriers<StressView, MemorySpace> stress_carriers(const ScalarField<MemorySpace>& mass,
                                                        const ScalarField<MemorySpace>& density,
                                                        const StressView& stress) {
  return {mass, density, stress};
}
template <int Dim, class MemorySpace>
NodeRates<Dim, MemorySpace> node_rates(const TensorField<Dim, MemorySpace>& velocity_gradient,
                                       const VectorField<Dim, MemorySpace>& acceleration) {
  return {velocity_gradient, acceleration};
}
/// The acceleration only: the loop does not store the velocity gradient.
template <int Dim, class MemorySpace>
NodeRates<Dim, MemorySpace> node_rates(const VectorField<Dim, MemorySpace>& acceleration) {
  return {TensorField<Dim, MemorySpace>(), acceleration};
}

}  // namespace spsph
