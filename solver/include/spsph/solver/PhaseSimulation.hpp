#pragma once
// A simulation as a list of phases, the walls they share, and couplings between phases, integrated
// together by one RK4 loop (Eqs. (4.107)-(4.112)) with one clock.
//
// A phase is one particle species with its own sets, material, method options, neighbour lists and
// RK4 fields (StandardSphPhase, StressParticlePhase). It provides
//   begin_step()                    copy its state into the first stage state
//   evaluate_rates(t)               the rates of its stage state at time t
//   advance_stage(stage, t)         accumulate the rates, form the next state, apply constraints
//   end_step(dt, step)              the once-per-step move (positions, lists) after step `step`
//   attach_walls(walls)             the rigid walls, once, before the first step
// and PhaseOutput for the driver. A coupling (SoilWaterCoupling.hpp: pore pressure, drag and
// volume fraction of Chapter 8) provides add_rates(t, phases...), called after every phase's
// rates and before the stage update, so it can add its terms to the rates of both phases, and may
// provide prepare_rates(t, phases...) (before the phases' rates: fields they read, e.g. the water
// fraction) and after_move(phases...) (after the once-per-step moves: its pair lists).

#include <spsph/solver/DummyWalls.hpp>
#include <spsph/solver/Rk4.hpp>
#include <spsph/solver/Simulation.hpp>
#include <spsph/solver/StepClock.hpp>

#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

namespace spsph {

template <int Dim, class ExecSpace, class Phases, class Couplings = std::tuple<>>
class PhaseSimulation;

template <int Dim, class ExecSpace, class... Phases, class... Couplings>
class PhaseSimulation<Dim, ExecSpace, std::tuple<Phases...>, std::tuple<Couplings...>>
    : public Simulation<Dim, typename ExecSpace::memory_space> {
 public:
  using memory_space = typename ExecSpace::memory_space;
  static_assert(sizeof...(Phases) >= 1, "a simulation needs at least one phase");

  PhaseSimulation(Real dt, Phases... phases, Couplings... couplings)
      : clock_(dt), phases_(std::move(phases)...), couplings_(std::move(couplings)...) {
    after_move();
  }

  /// Rigid walls of dummy nodes (Section 4.4), shared by every phase; before the first step.
  void set_walls(const DummyWalls<Dim, memory_space>& walls) {
    walls_ = walls;
    for_each_phase([&](auto& p) { p.attach_walls(walls_); });
  }

  void step() override {
    const Real t0 = clock_.time(), dt = clock_.dt();
    remove_walls_due(t0);
    for_each_phase([](auto& p) { p.begin_step(); });
    for (int s = 0; s < 4; ++s) {
      const rk4::Stage stage(s, dt);
      const Real t = stage.rate_time(t0);
      std::apply([&](auto&... c) { (prepare_coupling_rates(c, t), ...); }, couplings_);
      for_each_phase([&](auto& p) { p.evaluate_rates(t); });
      std::apply([&](auto&... c) { (add_coupling_rates(c, t), ...); }, couplings_);
      const Real t_state = stage.state_time(t0);
      for_each_phase([&](auto& p) { p.advance_stage(stage, t_state); });
    }
    const long step = clock_.steps() + 1;
    for_each_phase([&](auto& p) { p.end_step(dt, step); });
    after_move();
    clock_.advance();
    ExecSpace().fence();
  }

  Real time() const override { return clock_.time(); }
  long steps() const override { return clock_.steps(); }
  Real dt() const override { return clock_.dt(); }
  std::size_t phase_count() const override { return sizeof...(Phases); }
  PhaseOutput<Dim, memory_space>& phase_output(std::size_t p) override {
    PhaseOutput<Dim, memory_space>* out = nullptr;
    std::size_t k = 0;
    for_each_phase([&](auto& phase) {
      if (k++ == p) out = &phase;
    });
    if (!out) throw std::out_of_range("PhaseSimulation: no phase " + std::to_string(p));
    return *out;
  }
  const DummyWalls<Dim, memory_space>& walls() const override { return walls_; }

  /// The clock and every phase ("phase0/", "phase1/", ...). The walls are fixed by the set-up and
  /// the couplings keep no state between steps, so neither is stored.
  void archive_state(StateArchive& archive) override {
    long steps = clock_.steps();
    Real dt = clock_.dt();
    archive_value(archive, "clock/steps", steps);
    archive_value(archive, "clock/dt", dt);
    if (archive.restoring() && dt != clock_.dt())
      throw CheckpointMismatch("the checkpoint's time step differs from this run's (" + std::to_string(dt) + " s vs " +
                               std::to_string(clock_.dt()) + " s)");
    std::size_t k = 0;
    for_each_phase([&](auto& p) { p.archive_state(archive, "phase" + std::to_string(k++) + "/"); });
    if (archive.restoring()) {
      clock_.restore(steps);
      remove_walls_due(clock_.time());
      after_move();
    }
  }

  template <std::size_t P>
  auto& phase() {
    return std::get<P>(phases_);
  }
  template <std::size_t P>
  const auto& phase() const {
    return std::get<P>(phases_);
  }

 private:
  /// One coupling's terms, added to the rates of the phases it couples (it sees all of them).
  /// (A helper rather than a nested pack expansion, which nvcc does not parse.)
  template <class Coupling>
  void add_coupling_rates(Coupling& coupling, Real t) {
    std::apply([&](auto&... p) { coupling.add_rates(t, p...); }, phases_);
  }

  /// Walls removed by time t (wall.remove_at): the dummies' masses are zeroed in the Views every
  /// phase shares; a phase that derived data from them (the water's dummy masses) is told.
  void remove_walls_due(Real t) {
    if (!walls_.remove_due(ExecSpace(), t)) return;
    for_each_phase([](auto& p) {
      if constexpr (has_walls_changed<std::decay_t<decltype(p)>>::value) p.walls_changed();
    });
  }
  template <class Phase, class = void>
  struct has_walls_changed : std::false_type {};
  template <class Phase>
  struct has_walls_changed<Phase, std::void_t<decltype(std::declval<Phase&>().walls_changed())>> : std::true_type {};

  template <class Coupling, class = void>
  struct has_prepare_rates : std::false_type {};
  template <class Coupling>
  struct has_prepare_rates<
      Coupling, std::void_t<decltype(std::declval<Coupling&>().prepare_rates(Real(0), std::declval<Phases&>()...))>>
      : std::true_type {};
  template <class Coupling, class = void>
  struct has_after_move : std::false_type {};
  template <class Coupling>
  struct has_after_move<Coupling,
                        std::void_t<decltype(std::declval<Coupling&>().after_move(std::declval<Phases&>()...))>>
      : std::true_type {};

  template <class Coupling>
  void prepare_coupling_rates(Coupling& coupling, Real t) {
    if constexpr (has_prepare_rates<Coupling>::value)
      std::apply([&](auto&... p) { coupling.prepare_rates(t, p...); }, phases_);
  }
  /// After positions changed (construction, every step, a restore): the couplings' pair data.
  void after_move() {
    std::apply([&](auto&... c) { (coupling_after_move(c), ...); }, couplings_);
  }
  template <class Coupling>
  void coupling_after_move(Coupling& coupling) {
    if constexpr (has_after_move<Coupling>::value) std::apply([&](auto&... p) { coupling.after_move(p...); }, phases_);
  }

  template <class F>
  void for_each_phase(F&& f) {
    std::apply([&](auto&... p) { (f(p), ...); }, phases_);
  }

  StepClock clock_;
  std::tuple<Phases...> phases_;
  std::tuple<Couplings...> couplings_;
  DummyWalls<Dim, memory_space> walls_;
};

/// A simulation of one phase, with the accessors every phase has at hand (the base of the
/// StandardSphSolver and StressParticleSolver facades).
template <int Dim, class ExecSpace, class Phase>
class SinglePhaseSimulation : public PhaseSimulation<Dim, ExecSpace, std::tuple<Phase>> {
 public:
  using Base = PhaseSimulation<Dim, ExecSpace, std::tuple<Phase>>;
  using memory_space = typename ExecSpace::memory_space;
  using Base::Base;

  Phase& soil() { return this->template phase<0>(); }
  const Phase& soil() const { return this->template phase<0>(); }
  const auto& nodes() const { return soil().nodes(); }
  const auto& displacement() const { return soil().displacement(); }
  long neighbour_list_builds() const { return soil().neighbour_list_builds(); }
  Real sound_speed() const { return soil().sound_speed(); }
};

}  // namespace spsph
