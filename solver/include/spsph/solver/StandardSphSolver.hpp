#pragma once
// Standard SPH as a one-phase simulation: a PhaseSimulation of one StandardSphPhase, with the
// phase's accessors at hand (what tests, benchmarks and the driver build for a standard_sph case).

#include <spsph/solver/PhaseSimulation.hpp>
#include <spsph/solver/StandardSphPhase.hpp>

#include <stdexcept>
#include <tuple>

namespace spsph {

template <int Dim, class Material, class Kernel, class ExecSpace = DefaultExecSpace>
class StandardSphSolver
    : public PhaseSimulation<Dim, ExecSpace, std::tuple<StandardSphPhase<Dim, Material, Kernel, ExecSpace>>> {
 public:
  using Phase = StandardSphPhase<Dim, Material, Kernel, ExecSpace>;
  using Base = PhaseSimulation<Dim, ExecSpace, std::tuple<Phase>>;
  using memory_space = typename ExecSpace::memory_space;

  StandardSphSolver(NodeSet<Dim, memory_space> nodes, const Material& material, const Kernel& kernel,
                    const StandardSphSettings<Dim>& settings, NodeConstraints<Dim, memory_space> constraints)
      : Base(settings.dt, make_phase(nodes, material, kernel, settings, constraints)) {}

  /// Sets the initial stress (e.g. a geostatic state) before the first step.
  void set_stress(const typename Phase::Stress& s) { soil().set_stress(s); }

  Phase& soil() { return this->template phase<0>(); }
  const Phase& soil() const { return this->template phase<0>(); }
  const NodeSet<Dim, memory_space>& nodes() const { return soil().nodes(); }
  const typename Phase::Stress& stress() const { return soil().stress(); }
  const typename Phase::Scalar& plastic_strain() const { return soil().plastic_strain(); }
  const typename Phase::Vector& displacement() const { return soil().displacement(); }
  const NeighbourList<memory_space>& neighbours() const { return soil().neighbours(); }
  long neighbour_list_builds() const { return soil().neighbour_list_builds(); }
  const StandardSphSettings<Dim>& settings() const { return soil().settings(); }
  long free_surface_nodes() const { return soil().free_surface_nodes(); }
  Real sound_speed() const { return soil().sound_speed(); }

 private:
  static Phase make_phase(NodeSet<Dim, memory_space> nodes, const Material& material, const Kernel& kernel,
                          const StandardSphSettings<Dim>& settings, NodeConstraints<Dim, memory_space> constraints) {
    if (!(settings.dt > 0)) throw std::invalid_argument("StandardSphSolver: dt must be > 0");
    return Phase(nodes, material, kernel, settings, constraints);
  }
};

}  // namespace spsph
