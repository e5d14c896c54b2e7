#pragma once
// Stress-Particle SPH as a one-phase simulation: a PhaseSimulation of one StressParticlePhase, with
// the phase's accessors at hand (what tests, benchmarks and the driver build for a
// stress_particle_sph case).

#include <spsph/solver/PhaseSimulation.hpp>
#include <spsph/solver/StressParticlePhase.hpp>

namespace spsph {

template <int Dim, class Material, class Kernel, class ExecSpace = DefaultExecSpace>
class StressParticleSolver
    : public SinglePhaseSimulation<Dim, ExecSpace, StressParticlePhase<Dim, Material, Kernel, ExecSpace>> {
 public:
  using Phase = StressParticlePhase<Dim, Material, Kernel, ExecSpace>;
  using memory_space = typename ExecSpace::memory_space;

  /// The phase checks its settings (dt > 0 first) before it allocates anything.
  StressParticleSolver(NodeSet<Dim, memory_space> nodes, StressPointSet<Dim, memory_space> points,
                       const Material& material, const Kernel& kernel, const StressParticleSettings<Dim>& settings,
                       NodeConstraints<Dim, memory_space> constraints)
      : SinglePhaseSimulation<Dim, ExecSpace, Phase>(settings.dt,
                                                     Phase(nodes, points, material, kernel, settings, constraints)) {}

  const StressPointSet<Dim, memory_space>& stress_points() const { return this->soil().stress_points(); }
  const typename Phase::Stress& node_stress() const { return this->soil().node_stress(); }
  const typename Phase::Scalar& node_plastic_strain() const { return this->soil().node_plastic_strain(); }
  void refresh_interpolated_fields() { this->soil().refresh_interpolated_fields(); }
  const NeighbourList<memory_space>& node_to_stress_points() const { return this->soil().node_to_stress_points(); }
  const NeighbourList<memory_space>& stress_point_to_nodes() const { return this->soil().stress_point_to_nodes(); }
  int isolated_nodes() const { return this->soil().isolated_nodes(); }
  int adapted_nodes() const { return this->soil().adapted_nodes(); }
  long reset_stress_points() const { return this->soil().reset_stress_points(); }
};

}  // namespace spsph
