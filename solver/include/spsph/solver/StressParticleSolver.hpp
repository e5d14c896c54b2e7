#pragma once
// Stress-Particle SPH as a one-phase simulation: a PhaseSimulation of one StressParticlePhase, with
// the phase's accessors at hand (what tests, benchmarks and the driver build for a
// stress_particle_sph case).

#include <spsph/solver/PhaseSimulation.hpp>
#include <spsph/solver/StressParticlePhase.hpp>

#include <tuple>

namespace spsph {

template <int Dim, class Material, class Kernel, class ExecSpace = DefaultExecSpace>
class StressParticleSolver
    : public PhaseSimulation<Dim, ExecSpace, std::tuple<StressParticlePhase<Dim, Material, Kernel, ExecSpace>>> {
 public:
  using Phase = StressParticlePhase<Dim, Material, Kernel, ExecSpace>;
  using Base = PhaseSimulation<Dim, ExecSpace, std::tuple<Phase>>;
  using memory_space = typename ExecSpace::memory_space;

  /// The phase checks its settings (dt > 0 first) before it allocates anything.
  StressParticleSolver(NodeSet<Dim, memory_space> nodes, StressPointSet<Dim, memory_space> points,
                       const Material& material, const Kernel& kernel, const StressParticleSettings<Dim>& settings,
                       NodeConstraints<Dim, memory_space> constraints)
      : Base(settings.dt, Phase(nodes, points, material, kernel, settings, constraints)) {}

  Phase& soil() { return this->template phase<0>(); }
  const Phase& soil() const { return this->template phase<0>(); }
  const NodeSet<Dim, memory_space>& nodes() const { return soil().nodes(); }
  const StressPointSet<Dim, memory_space>& stress_points() const { return soil().stress_points(); }
  const typename Phase::Vector& displacement() const { return soil().displacement(); }
  const typename Phase::Stress& node_stress() const { return soil().node_stress(); }
  const typename Phase::Scalar& node_plastic_strain() const { return soil().node_plastic_strain(); }
  void refresh_interpolated_fields() { soil().refresh_interpolated_fields(); }
  Real sound_speed() const { return soil().sound_speed(); }
  const NeighbourList<memory_space>& node_to_stress_points() const { return soil().node_to_stress_points(); }
  const NeighbourList<memory_space>& stress_point_to_nodes() const { return soil().stress_point_to_nodes(); }
  long neighbour_list_builds() const { return soil().neighbour_list_builds(); }
  int isolated_nodes() const { return soil().isolated_nodes(); }
  int adapted_nodes() const { return soil().adapted_nodes(); }
  long reset_stress_points() const { return soil().reset_stress_points(); }
};

}  // namespace spsph
