#pragma once
// What the driver sees of a simulation: a list of phases behind PhaseOutput, the walls, and the
// clock. Whatever the methods, materials and kernels of the phases, the driver (solver/src/RunLoop.cpp and the output
// files of RunOutput.hpp) steps it and reads it through this interface only.

#include <spsph/solver/DummyWalls.hpp>
#include <spsph/solver/PhaseOutput.hpp>
#include <spsph/solver/StateArchiveViews.hpp>

#include <cstddef>
#include <string>

namespace spsph {

template <int Dim, class MemorySpace = DefaultMemorySpace>
class Simulation {
 public:
  virtual ~Simulation() = default;
  /// One RK4 step of every phase, then the once-per-step moves.
  virtual void step() = 0;
  virtual Real time() const = 0;
  virtual long steps() const = 0;
  virtual Real dt() const = 0;
  virtual std::size_t phase_count() const = 0;
  virtual PhaseOutput<Dim, MemorySpace>& phase_output(std::size_t p) = 0;
  virtual const DummyWalls<Dim, MemorySpace>& walls() const = 0;
  /// Saves the state a restart needs (clock, every phase), or restores it into a simulation set up
  /// from the same case; throws CheckpointMismatch if the archive does not fit.
  virtual void archive_state(StateArchive& archive) = 0;
};

}  // namespace spsph
