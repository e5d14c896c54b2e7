#pragma once
// What the driver (output frames, probes, flow metrics, the summary) sees of a phase: its particle
// sets as Views, whatever method carries its stress. A phase implements PhaseOutput; the driver
// never knows which method it runs.

#include <spsph/core/StressLayout.hpp>
#include <spsph/core/Types.hpp>

#include <cstddef>
#include <string>

namespace spsph {

/// The fields of one particle set. Views the set does not have are empty (extent 0): stress-points
/// have no displacement, and carry no density in output; soil has no pore pressure unless coupled
/// with water, water no plastic strain.
template <int Dim, class MemorySpace>
struct ParticleFieldViews {
  VectorField<Dim, MemorySpace> position, velocity, displacement;
  ComponentField<StressLayout<Dim>::count, MemorySpace> stress;
  ScalarField<MemorySpace> plastic_strain, mass, density;
  ScalarField<MemorySpace> pressure;  // p_w [Pa]: water nodes (and soil nodes coupled with water)
  std::size_t size() const { return position.extent(0); }
};

template <int Dim, class MemorySpace>
class PhaseOutput {
 public:
  using Fields = ParticleFieldViews<Dim, MemorySpace>;
  virtual ~PhaseOutput() = default;
  /// Brings derived fields (stress interpolated onto the nodes, ...) to the end-of-step state.
  virtual void refresh_for_output() = 0;
  /// The nodes: position, velocity, displacement since t = 0, stress and plastic strain (on the
  /// nodes, or interpolated onto them), mass, density.
  virtual Fields node_fields() const = 0;
  /// The stress-points (position, velocity as interpolated, stress, plastic strain); empty when
  /// the stress lives on the nodes.
  virtual Fields stress_point_fields() const = 0;
  /// The particles that integrate the stress (position, mass, density, stress): the nodes in
  /// Standard SPH, the stress-points in Stress-Particle SPH.
  virtual Fields stress_carrier() const = 0;
  /// The numerical sound speed c of the phase's material [m/s] (Eq. (4.117)); the weakly
  /// compressible model assumes particle speeds well below it.
  virtual Real sound_speed() const = 0;
  /// How often the phase's neighbour lists were built: once at set-up, then whenever particles
  /// moved further than the Verlet skin allows (with positions fixed, never again). Reported in
  /// summary.json, so that a run's list-build cost can be read beside its wall time.
  virtual long neighbour_list_builds() const = 0;
};

}  // namespace spsph
