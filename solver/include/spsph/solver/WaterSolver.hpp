#pragma once
// Water alone as a one-phase simulation (phi_w = 1): a PhaseSimulation of one WaterPhase, the
// reduction of the two-phase model that the thesis checks with the water column (L2867).

#include <spsph/solver/PhaseSimulation.hpp>
#include <spsph/solver/WaterPhase.hpp>

#include <stdexcept>

namespace spsph {

template <int Dim, class Kernel, class ExecSpace = DefaultExecSpace>
class WaterSolver : public PhaseSimulation<Dim, ExecSpace, std::tuple<WaterPhase<Dim, Kernel, ExecSpace>>> {
 public:
  using Phase = WaterPhase<Dim, Kernel, ExecSpace>;
  using Base = PhaseSimulation<Dim, ExecSpace, std::tuple<Phase>>;
  using memory_space = typename ExecSpace::memory_space;

  WaterSolver(NodeSet<Dim, memory_space> nodes, const Kernel& kernel, const WaterSettings<Dim>& settings)
      : Base(checked_dt(settings), Phase(nodes, kernel, settings)) {}

  Phase& water() { return this->template phase<0>(); }
  const Phase& water() const { return this->template phase<0>(); }

 private:
  static Real checked_dt(const WaterSettings<Dim>& settings) {
    if (!(settings.dt > 0)) throw std::invalid_argument("WaterSolver: dt must be > 0");
    return settings.dt;
  }
};

}  // namespace spsph
