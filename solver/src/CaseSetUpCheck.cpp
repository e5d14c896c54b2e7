// `spsph validate`'s dry run: the simulation and its probes built as run_case builds them (each
// set-up check that needs the particles: boundary selectors that match no node, probes, walls),
// then dropped, with nothing written.

#include "MakeSimulation.hpp"
#include "RunOutput.hpp"

#include <spsph/solver/RunCase.hpp>

#include <stdexcept>
#include <string>

namespace spsph {

namespace {

template <int Dim>
void build_and_drop(const io::CaseConfig& config) {
  const auto simulation = setup::make_simulation<Dim>(config, nullptr);
  const setup::ProbeRecorder<Dim> probes(config, *simulation, nullptr);
}

}  // namespace

void check_case_set_up(const io::CaseConfig& config) {
  check_case_supported(config);
  case_time_step(config);
  check_run_length(config, RunOptions{});
  switch (config.dim) {
    case 1:
      return build_and_drop<1>(config);
    case 2:
      return build_and_drop<2>(config);
    case 3:
      return build_and_drop<3>(config);
  }
  throw std::logic_error("check_case_set_up: dim = " + std::to_string(config.dim) + " passed the case checks");
}

}  // namespace spsph
