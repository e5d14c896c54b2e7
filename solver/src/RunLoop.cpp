// The run: case -> simulation -> time loop with output -> summary. Solver-agnostic: it sees the
// simulation through Simulation / PhaseOutput only (MakeSimulation.hpp builds it).

#include "HostCopy.hpp"
#include "MakeSimulation.hpp"
#include "RunOutput.hpp"

#include <spsph/io/Names.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>

namespace spsph {

namespace setup {
namespace {

long steps_to_run(const io::CaseConfig& config, const RunOptions& options, double dt, long& steps_to_end) {
  const double end_time = options.end_time.value_or(config.time.end_time);
  const long max_steps = options.max_steps.value_or(config.time.max_steps);
  steps_to_end = static_cast<long>(std::ceil(end_time / dt - 1e-9));
  return max_steps > 0 ? std::min(max_steps, steps_to_end) : steps_to_end;
}

template <int Dim>
void log_start(std::ostream* log, const io::CaseConfig& config, Simulation<Dim, MS>& simulation, long total_steps,
               long steps_to_end, const RunOptions& options) {
  if (!log) return;
  const auto& phase = simulation.phase_output(0);
  const std::size_t points = phase.stress_point_fields().size();
  const double dt = simulation.dt(), end_time = options.end_time.value_or(config.time.end_time);
  *log << "case " << config.name << ": " << phase.node_fields().size() << " nodes, " << Dim << "D, "
       << io::to_string(config.material.model) << ", " << method_description(config)
       << (points > 0 ? " (" + std::to_string(points) + " stress-points)" : "") << ", dt = " << dt << " s, "
       << total_steps << " steps to t = " << std::min(end_time, total_steps * dt)
       << (total_steps < steps_to_end ? " s (--max-steps)" : " s") << ", on " << Exec::name() << " ("
       << Exec().concurrency() << " threads)\n";
}

template <int Dim>
RunResult finish_run(const io::CaseConfig& config, const RunOptions& options, Simulation<Dim, MS>& simulation,
                     double wall, const ProbeRecorder<Dim>& probes, const std::optional<FlowTracker>& flow) {
  RunResult result;
  result.output_directory = options.output_directory;
  result.summary = run_summary<Dim>(config, simulation, wall);
  if (flow) flow->add_to(result.summary);
  probes.add_to(result.summary, config);
  io::write_summary_json(options.output_directory / "summary.json", result.summary);
  if (options.log)
    *options.log << "done: " << simulation.steps() << " steps in " << format_duration(wall) << " (" << std::scientific
                 << std::setprecision(3) << result.summary.node_steps_per_s << " node-steps/s)\n"
                 << std::defaultfloat << "output: " << options.output_directory.string()
                 << "/ (output.xmf opens in ParaView; probes.csv; summary.json)\n";
  return result;
}

template <int Dim>
RunResult run(const io::CaseConfig& config, const RunOptions& options) {
  auto simulation = make_simulation<Dim>(config, options.log);
  ProbeRecorder<Dim> probes(config, *simulation, options.log);  // throws before anything is written
  long steps_to_end = 0;
  const long total_steps = steps_to_run(config, options, simulation->dt(), steps_to_end);
  const auto& dir = options.output_directory;
  std::filesystem::create_directories(dir);
  io::FrameWriter frames(dir, "output");
  probes.open(dir);
  std::optional<FlowTracker> flow;
  if (Dim == 2 && config.method.update_positions) flow.emplace(dir, config.dx);
  auto write_frame = [&]() {
    for (std::size_t p = 0; p < simulation->phase_count(); ++p) simulation->phase_output(p).refresh_for_output();
    frames.write_frame(simulation->steps(), simulation->time(), frames_of<Dim>(*simulation));
    if (flow) flow->record_frame(simulation->time(), flatten(simulation->phase_output(0).node_fields().position));
  };
  auto track_energy = [&]() {
    if (flow) flow->track_energy(simulation->time(), kinetic_energy<Dim>(*simulation));
  };
  log_start<Dim>(options.log, config, *simulation, total_steps, steps_to_end, options);
  track_energy();
  write_frame();
  probes.record(*simulation);
  const double dt = simulation->dt(), interval = config.time.output_interval;
  double next_output = interval > 0 ? interval : std::numeric_limits<double>::infinity();
  long last_frame_step = 0;
  ProgressReporter progress(options.log, options.live_progress, total_steps,
                            simulation->phase_output(0).node_fields().size());
  const auto start = std::chrono::steady_clock::now();
  for (long s = 0; s < total_steps; ++s) {
    simulation->step();
    track_energy();
    probes.record(*simulation);
    if (simulation->time() >= next_output - 1e-9 * dt) {
      write_frame();
      last_frame_step = simulation->steps();
      while (next_output <= simulation->time() + 1e-9 * dt) next_output += interval;
    }
    progress.report(s + 1, simulation->time());
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (last_frame_step != simulation->steps()) write_frame();
  probes.close();
  if (flow) flow->close();
  frames.close();
  return finish_run(config, options, *simulation, wall, probes, flow);
}

}  // namespace
}  // namespace setup

RunResult run_case(const io::CaseConfig& config, const RunOptions& options) {
  check_case_supported(config);
  case_time_step(config);  // refuse before anything is written
  check_run_length(config, options);
  switch (config.dim) {
    case 1:
      return setup::run<1>(config, options);
    case 2:
      return setup::run<2>(config, options);
    case 3:
      return setup::run<3>(config, options);
  }
  throw std::logic_error("run_case: dim = " + std::to_string(config.dim) + " passed the case checks");
}

}  // namespace spsph
