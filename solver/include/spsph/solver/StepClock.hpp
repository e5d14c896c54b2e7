#pragma once
// Time and step bookkeeping of a run, kept once for every phase: the time is steps x dt, not a
// running sum, so it does not drift over 1e5 steps.

#include <spsph/core/Types.hpp>

#include <stdexcept>

namespace spsph {

class StepClock {
 public:
  StepClock() = default;
  explicit StepClock(Real dt) : dt_(dt) {
    if (!(dt > 0)) throw std::invalid_argument("StepClock: dt must be > 0");
  }
  Real dt() const { return dt_; }
  long steps() const { return steps_; }
  Real time() const { return static_cast<Real>(steps_) * dt_; }
  /// Called once at the end of every step, after the particles moved.
  void advance() { ++steps_; }
  /// Restoring a checkpoint: the clock as it was after `steps` steps.
  void restore(long steps) {
    if (steps < 0) throw std::invalid_argument("StepClock: a negative step count");
    steps_ = steps;
  }

 private:
  Real dt_ = 0;
  long steps_ = 0;
};

}  // namespace spsph
