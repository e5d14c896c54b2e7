#pragma once
// The classic fourth-order Runge-Kutta scheme of Eqs. (4.98)-(4.100), (4.107)-(4.112), as field
// updates: stage states phi_s = phi^t + a_s dt k_{s-1} with a = (1/2, 1/2, 1) and the final
// phi^{t+dt} = phi^t + dt/6 (k1 + 2 k2 + 2 k3 + k4).
//
// The one copy of the scheme: every phase keeps one rk4::Field per integrated quantity (velocity,
// stress, plastic strain, density) and the simulation (PhaseSimulation.hpp) walks the stages.

#include <spsph/core/Types.hpp>

#include <string>

namespace spsph::rk4 {

/// Stage-time fractions c_s and weights b_s of the classic scheme.
constexpr Real stage_time[4] = {0, 0.5, 0.5, 1};
constexpr Real weight[4] = {1.0 / 6, 2.0 / 6, 2.0 / 6, 1.0 / 6};

/// What a stage's update needs of the stage: b_s dt, c_{s+1} dt, and whether it is the first or last.
struct StageUpdate {
  Real weight_dt = 0, next_fraction_dt = 0;
  bool first = false, last = false;
};

/// One of the four stages of a step of size dt.
struct Stage {
  int index = 0;
  Real dt = 0;
  Stage(int s, Real step) : index(s), dt(step) {}
  bool first() const { return index == 0; }
  bool last() const { return index == 3; }
  /// b_s dt: this stage's rate's weight in the final update.
  Real weight_dt() const { return weight[index] * dt; }
  /// c_{s+1} dt: how far the next stage state lies from the base state (0 after the last stage).
  Real next_fraction_dt() const { return last() ? Real(0) : stage_time[index + 1] * dt; }
  /// The time of this stage's rates, for a step that starts at t0.
  Real rate_time(Real t0) const { return t0 + stage_time[index] * dt; }
  /// The time of the state this stage produces: the next stage's, or t0 + dt after the last.
  Real state_time(Real t0) const { return last() ? t0 + dt : t0 + next_fraction_dt(); }
  StageUpdate update() const { return {weight_dt(), next_fraction_dt(), first(), last()}; }
};

/// The update of one value: acc += weight * dt * k; and, unless `last`, stage = base + next_fraction
/// * dt * k. On the last stage, base becomes base + acc (the new state). The scheme's arithmetic,
/// written once: accumulate_stage and the fused per-node stage updates of the phases call it.
KOKKOS_INLINE_FUNCTION void update_value(Real& base, Real k, Real& acc, Real& stage, const StageUpdate& u) {
  const Real a = (u.first ? Real(0) : acc) + u.weight_dt * k;
  if (u.last) {
    base += a;
    stage = base;
  } else {
    acc = a;
    stage = base + u.next_fraction_dt * k;
  }
}

/// update_value on every component of element i of rank-1 or rank-2 Views.
template <class View>
KOKKOS_INLINE_FUNCTION void update_element(const View& base, const View& k, const View& acc, const View& stage,
                                           std::size_t i, const StageUpdate& u) {
  if constexpr (static_cast<int>(View::rank) == 1) {
    update_value(base(i), k(i), acc(i), stage(i), u);
  } else {
    const int nc = static_cast<int>(base.extent(1));
    for (int c = 0; c < nc; ++c) update_value(base(i, c), k(i, c), acc(i, c), stage(i, c), u);
  }
}

/// update_element over every element. Works on rank-1 and rank-2 Views.
template <class ExecSpace, class View>
void accumulate_stage(const ExecSpace& exec, const View& base, const View& k, const View& acc, const View& stage,
                      Real stage_weight_dt, Real next_fraction_dt, bool first, bool last) {
  const StageUpdate u{stage_weight_dt, next_fraction_dt, first, last};
  Kokkos::parallel_for(
      "spsph::rk4_stage", Kokkos::RangePolicy<ExecSpace>(exec, 0, base.extent(0)),
      KOKKOS_LAMBDA(const std::size_t i) { update_element(base, k, acc, stage, i, u); });
}

/// One integrated quantity: `state` (phi^t, the particle set's own field, updated in place at the
/// end of the step), the stage state phi_s the rates are evaluated on, the weighted sum of rates
/// so far, and the rate k_s of the current stage.
template <class View>
struct Field {
  View state, stage, acc, rate;

  Field() = default;
  /// Allocates stage, accumulator and rate like `state`, labelled `<label>.stage` etc.
  Field(const View& state_view, const std::string& label) : state(state_view) {
    const std::size_t n = state_view.extent(0);
    stage = View(label + ".stage", n);
    acc = View(label + ".acc", n);
    rate = View(label + ".rate", n);
  }
  /// Start of a step: the first stage state is phi^t.
  template <class ExecSpace>
  void begin(const ExecSpace& exec) const {
    Kokkos::deep_copy(exec, stage, state);
  }
  /// After stage s's rate is in `rate`: accumulate it and form the next stage state (or, after the
  /// last stage, the new state in `state`).
  template <class ExecSpace>
  void accumulate(const ExecSpace& exec, const Stage& s) const {
    const StageUpdate u = s.update();
    accumulate_stage(exec, state, rate, acc, stage, u.weight_dt, u.next_fraction_dt, u.first, u.last);
  }
  /// The same for element i alone, inside a kernel that updates several fields per element.
  KOKKOS_INLINE_FUNCTION void accumulate_element(std::size_t i, const StageUpdate& u) const {
    update_element(state, rate, acc, stage, i, u);
  }
  /// The state stage s produced: the next stage state, or the new state after the last stage.
  const View& produced(const Stage& s) const { return s.last() ? state : stage; }
};

}  // namespace spsph::rk4
