#pragma once
// Standard SPH as a one-phase simulation: a PhaseSimulation of one StandardSphPhase, with the
// phase's accessors at hand (what tests, benchmarks and the driver build for a standard_sph case).

#include <spsph/solver/PhaseSimulation.hpp>
#include <spsph/solver/StandardSphPhase.hpp>

#include <stdexcept>

namespace spsph {

template <int Dim, class Material, class Kernel, class ExecSpace = DefaultExecSpace>
class StandardSphSolver
    : public SinglePhaseSimulation<Dim, ExecSpace, StandardSphPhase<Dim, Material, Kernel, ExecSpace>> {
 public:
  using Phase = StandardSphPhase<Dim, Material, Kernel, ExecSpace>;
  using memory_space = typename ExecSpace::memory_space;

  StandardSphSolver(NodeSet<Dim, memory_space> nodes, const Material& material, const Kernel& kernel,
                    const StandardSphSettings<Dim>& settings, NodeConstraints<Dim, memory_space> constraints)
      : SinglePhaseSimulation<Dim, ExecSpace, Phase>(settings.dt,
                                                     make_phase(nodes, material, kernel, settings, constraints)) {}

  /// Sets the initial stress (e.g. a geostatic state) before the first step.
  void set_stress(const typename Phase::Stress& s) { this->soil().set_stress(s); }
  const typename Phase::Stress& stress() const { return this->soil().stress(); }
  const typename Phase::Scalar& plastic_strain() const { return this->soil().plastic_strain(); }
  const NeighbourList<memory_space>& neighbours() const { return this->soil().neighbours(); }
  const StandardSphSettings<Dim>& settings() const { return this->soil().settings(); }
  long free_surface_nodes() const { return this->soil().free_surface_nodes(); }

 private:
  static Phase make_phase(NodeSet<Dim, memory_space> nodes, const Material& material, const Kernel& kernel,
                          const StandardSphSettings<Dim>& settings, NodeConstraints<Dim, memory_space> constraints) {
    if (!(settings.dt > 0)) throw std::invalid_argument("StandardSphSolver: dt must be > 0");
    return Phase(nodes, material, kernel, settings, constraints);
  }
};

}  // namespace spsph
