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

/// Per-particle quotients that pair sums take of every source particle: V = m / rho and
/// m / rho^2. Formed once per particle (update_particle_volumes) instead of once per pair: the
/// same operations on the same values, so the sums that use them are bitwise unchanged, and a
/// pair costs no division.
template <class MemorySpace>
struct ParticleVolumes {
  ScalarField<MemorySpace> volume, mass_over_density2;
};

/// Particles that carry a stress (the stress-points of Stress-Particle SPH): mass, density, their
/// volumes (update_particle_volumes of the same mass and density) and the stage stress (any
/// rank-2 View of StressLayout components).
template <class StressView, class MemorySpace>
struct StressCarriers {
  ScalarField<MemorySpace> mass, density;
  ParticleVolumes<MemorySpace> volumes;
  StressView stress;
};

/// volumes.volume(i) = mass(i) / density(i), volumes.mass_over_density2(i) = mass(i) / (density(i)^2);
/// the Views are (re)allocated when their size differs.
template <class ExecSpace, class MemorySpace>
void update_particle_volumes(const ExecSpace& exec, const ScalarField<MemorySpace>& mass,
                             const ScalarField<MemorySpace>& density, ParticleVolumes<MemorySpace>& volumes) {
  const std::size_t n = mass.extent(0);
  if (volumes.volume.extent(0) != n) {
    volumes.volume = ScalarField<MemorySpace>(Kokkos::view_alloc("spsph::volume", Kokkos::WithoutInitializing), n);
    volumes.mass_over_density2 =
        ScalarField<MemorySpace>(Kokkos::view_alloc("spsph::mass_over_density2", Kokkos::WithoutInitializing), n);
  }
  const auto volume = volumes.volume, specific = volumes.mass_over_density2;
  Kokkos::parallel_for(
      "spsph::particle_volumes", Kokkos::RangePolicy<ExecSpace>(exec, 0, n), KOKKOS_LAMBDA(const int i) {
        const Real rho = density(i);
        volume(i) = mass(i) / rho;
        specific(i) = mass(i) / (rho * rho);
      });
}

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
                                                        const ParticleVolumes<MemorySpace>& volumes,
                                                        const StressView& stress) {
  return {mass, density, volumes, stress};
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
