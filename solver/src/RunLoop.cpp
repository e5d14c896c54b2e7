// The run: case -> simulation -> time loop with output -> summary. Solver-agnostic: it sees the
// simulation through Simulation / PhaseOutput only (MakeSimulation.hpp builds it).

#include "HostCopy.hpp"
#include "MakeSimulation.hpp"
#include "RunOutput.hpp"

#include <spsph/core/BuildInfo.hpp>
#include <spsph/core/ParallelSettings.hpp>
#include <spsph/io/CheckpointFile.hpp>
#include <spsph/io/Names.hpp>
#include <spsph/solver/KernelTimers.hpp>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <iomanip>
#include <optional>
#include <ostream>
#include <sstream>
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
  std::string nodes = std::to_string(phase.node_fields().size()) + " nodes";
  if (simulation.phase_count() > 1 && config.phase_names.size() == simulation.phase_count()) {
    nodes.clear();
    for (std::size_t p = 0; p < simulation.phase_count(); ++p)
      nodes += (p ? " + " : "") + std::to_string(simulation.phase_output(p).node_fields().size()) + " " +
               config.phase_names[p];
    nodes += " nodes";
  }
  *log << "case " << config.name << ": " << nodes << ", " << Dim << "D, " << io::to_string(config.material.model)
       << ", " << method_description(config) << (points > 0 ? " (" + std::to_string(points) + " stress-points)" : "")
       << ", dt = " << dt << " s, " << total_steps << " steps to t = " << std::min(end_time, total_steps * dt)
       << (total_steps < steps_to_end ? " s (--max-steps)" : " s") << ", on " << parallel_description() << "\n";
}

/// The time loop's own bookkeeping between steps (also in checkpoints): when the next frame and
/// checkpoint are due, and which step the last frame showed.
struct LoopState {
  double output_interval = 0, checkpoint_interval = 0;
  double next_output = std::numeric_limits<double>::infinity();
  double next_checkpoint = std::numeric_limits<double>::infinity();
  long last_frame_step = 0, last_checkpoint_step = -1;
  std::size_t frames = 0;  // frames written, restored: frames to keep

  LoopState(double output, double checkpoint) : output_interval(output), checkpoint_interval(checkpoint) {
    if (output > 0) next_output = output;
    if (checkpoint > 0) next_checkpoint = checkpoint;
  }
  bool checkpoints() const { return checkpoint_interval > 0; }

  static bool due(double next, double time, double dt) { return time >= next - 1e-9 * dt; }
  static void advance(double& next, double interval, double time, double dt) {
    while (next <= time + 1e-9 * dt) next += interval;
  }

  void archive_state(io::StateArchive& archive, double time, double dt) {
    io::archive_value(archive, "run/next_output", next_output);
    io::archive_value(archive, "run/last_frame_step", last_frame_step);
    io::archive_value(archive, "run/frames", frames);
    // The checkpoint interval may change on a restart: the next one is due at its next multiple.
    if (archive.restoring() && checkpoints()) {
      next_checkpoint = checkpoint_interval;
      advance(next_checkpoint, checkpoint_interval, time, dt);
    }
  }
};

template <int Dim>
RunResult finish_run(const io::CaseConfig& config, const RunOptions& options, Simulation<Dim, MS>& simulation,
                     double wall, long steps_timed, const ProbeRecorder<Dim>& probes,
                     const std::deque<FlowTracker>& flows, RunResult result) {
  result.output_directory = options.output_directory;
  result.summary = run_summary<Dim>(config, simulation, wall, steps_timed);
  result.summary.extra_strings.push_back({"status", to_string(result.status)});
  if (result.status == RunStatus::Diverged) result.summary.extra_strings.push_back({"divergence", result.problem});
  if (result.status == RunStatus::Interrupted)
    result.summary.extra_strings.push_back({"signal", result.signal == SIGTERM ? "SIGTERM" : "SIGINT"});
  if (std::filesystem::exists(options.output_directory / "checkpoint.h5"))
    result.summary.extra_strings.push_back({"checkpoint", "checkpoint.h5"});
  for (const auto& flow : flows) flow.add_to(result.summary);
  probes.add_to(result.summary, config);
  io::write_summary_json(options.output_directory / "summary.json", result.summary);
  if (options.log && result.status == RunStatus::Completed)
    *options.log << "done: " << steps_timed << " steps in " << format_duration(wall) << " (" << std::scientific
                 << std::setprecision(3) << result.summary.node_steps_per_s << " node-steps/s)\n"
                 << std::defaultfloat << "output: " << options.output_directory.string()
                 << "/ (output.xmf opens in ParaView; probes.csv; summary.json)\n";
  if (options.log && result.status == RunStatus::Interrupted)
    *options.log << "interrupted at step " << simulation.steps() << ", t = " << simulation.time()
                 << " s: continue with `spsph run --restart " << (options.output_directory / "checkpoint.h5").string()
                 << "`\n";
  return result;
}

/// Whether two paths name the same existing directory.
bool same_directory(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code ec;
  return std::filesystem::exists(a, ec) && std::filesystem::exists(b, ec) && std::filesystem::equivalent(a, b, ec);
}

template <int Dim>
RunResult run(const io::CaseConfig& config, const RunOptions& options) {
  auto simulation = make_simulation<Dim>(config, options.log);
  ProbeRecorder<Dim> probes(config, *simulation, options.log);  // throws before anything is written
  long steps_to_end = 0;
  const long total_steps = steps_to_run(config, options, simulation->dt(), steps_to_end);
  const double dt = simulation->dt();
  std::deque<FlowTracker> flows = flow_trackers(config, Dim);
  LoopState loop(config.time.output_interval, options.checkpoint_interval.value_or(config.output.checkpoint_interval));

  // A restart restores everything before the output directory is touched: a checkpoint that does
  // not fit leaves nothing behind.
  std::optional<std::filesystem::path> continued;
  if (options.restart) {
    io::CheckpointReader checkpoint(*options.restart);
    if (checkpoint.info().dim != Dim)
      throw io::CheckpointMismatch("the checkpoint is of a " + std::to_string(checkpoint.info().dim) + "D run");
    simulation->archive_state(checkpoint);
    probes.archive_state(checkpoint);
    for (auto& flow : flows) flow.archive_state(checkpoint);
    loop.archive_state(checkpoint, simulation->time(), dt);
    if (simulation->steps() >= total_steps)
      throw CaseSetupError("--restart: the checkpoint is at step " + std::to_string(simulation->steps()) +
                           " (t = " + std::to_string(simulation->time()) + " s), the run ends at step " +
                           std::to_string(total_steps) + ": give a later --end-time or a larger --max-steps");
    continued = std::filesystem::absolute(*options.restart).parent_path();
  }
  using Start = OutputDirectory::Start;
  const bool in_place = continued && same_directory(*continued, options.output_directory);
  OutputDirectory directory(options.output_directory, in_place            ? Start::Continue
                                                      : options.overwrite ? Start::Overwrite
                                                                          : Start::Fresh);
  const auto& dir = directory.path();
  io::FrameWriter frames = continued ? io::continue_frames(dir, "output", *continued / "output.h5", loop.frames)
                                     : io::FrameWriter(dir, "output");
  probes.open(dir, continued);
  for (auto& flow : flows) flow.open(dir, continued);

  auto write_frame = [&]() {
    for (std::size_t p = 0; p < simulation->phase_count(); ++p) simulation->phase_output(p).refresh_for_output();
    frames.write_frame(simulation->steps(), simulation->time(), frames_of<Dim>(*simulation, config.phase_names));
    for (auto& flow : flows) {
      const auto nodes = simulation->phase_output(flow.phase()).node_fields();
      flow.record_frame(simulation->time(), flatten(nodes.position), flatten(nodes.velocity));
    }
  };
  auto track_energy = [&]() {
    for (auto& flow : flows) flow.track_energy(simulation->time(), kinetic_energy<Dim>(*simulation, flow.phase()));
  };
  auto write_checkpoint = [&]() {
    io::CheckpointInfo info;
    info.spsph_version = build_info().spsph_version;
    info.case_source = options.case_text.source, info.case_text = options.case_text.text;
    info.case_overrides = options.case_text.overrides;
    info.dim = Dim, info.steps = simulation->steps(), info.time = simulation->time();
    io::CheckpointWriter checkpoint(dir / "checkpoint.h5", info);
    loop.frames = frames.frames();
    simulation->archive_state(checkpoint);
    probes.archive_state(checkpoint);
    for (auto& flow : flows) flow.archive_state(checkpoint);
    loop.archive_state(checkpoint, simulation->time(), dt);
    checkpoint.commit();
    loop.last_checkpoint_step = simulation->steps();
  };

  StopSignals signals;
  log_start<Dim>(options.log, config, *simulation, total_steps, steps_to_end, options);
  if (continued) {
    if (options.log)
      *options.log << "continuing from " << options.restart->string() << " at step " << simulation->steps()
                   << ", t = " << simulation->time() << " s\n";
  } else {
    track_energy();
    write_frame();
    probes.record(*simulation);
  }
  RunResult result;
  ProgressReporter progress(options.log, options.live_progress, simulation->steps(), total_steps,
                            simulation->phase_output(0).node_fields().size());
  std::optional<KernelTimers> timers;  // the stepping loop only, not the set-up
  if (options.kernel_timers) timers.emplace();
  const auto start = std::chrono::steady_clock::now();
  const long first_step = simulation->steps();
  while (simulation->steps() < total_steps) {
    std::string step_failure;  // what a step threw on a state that had diverged within it
    try {
      simulation->step();
    } catch (const std::exception& e) {
      // E.g. a cell grid over positions near 1e308 after a blow-up: that is a divergence (exit 3),
      // not a failure of the run. A step that throws on a sound state is one (exit 1).
      if (!find_divergence<Dim>(*simulation)) throw;
      step_failure = e.what();
    }
    const long step = simulation->steps() + (step_failure.empty() ? 0 : 1);
    const double time = step_failure.empty() ? simulation->time() : simulation->time() + dt;
    if (const auto bad = find_divergence<Dim>(*simulation)) {
      std::ostringstream problem;
      problem << "step " << step << " (t = " << time << " s): " << bad->what;
      if (!step_failure.empty()) problem << " (the step stopped: " << step_failure << ")";
      problem << "; the last good frame is step " << loop.last_frame_step;
      result.status = RunStatus::Diverged, result.problem = problem.str();
      break;
    }
    track_energy();
    probes.record(*simulation);
    if (LoopState::due(loop.next_output, time, dt)) {
      write_frame();
      loop.last_frame_step = simulation->steps();
      LoopState::advance(loop.next_output, loop.output_interval, time, dt);
    }
    if (LoopState::due(loop.next_checkpoint, time, dt)) {
      write_checkpoint();
      LoopState::advance(loop.next_checkpoint, loop.checkpoint_interval, time, dt);
    }
    progress.report(simulation->steps(), time);
    if ((result.signal = signals.received()) != 0) {
      result.status = RunStatus::Interrupted;
      break;
    }
  }
  progress.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (timers) {
    timers->stop();
    timers->report(*options.kernel_timers, simulation->steps() - first_step);
  }
  if (result.status != RunStatus::Diverged) {
    // The checkpoint comes before the closing frame, which a restart does not keep.
    const bool checkpoint_now = result.status == RunStatus::Interrupted || loop.checkpoints();
    if (checkpoint_now && loop.last_checkpoint_step != simulation->steps()) write_checkpoint();
    if (loop.last_frame_step != simulation->steps()) write_frame();
  }
  probes.close();
  for (auto& flow : flows) flow.close();
  frames.close();
  return finish_run(config, options, *simulation, wall, simulation->steps() - first_step, probes, flows,
                    std::move(result));
}

}  // namespace
}  // namespace setup

const char* to_string(RunStatus status) {
  switch (status) {
    case RunStatus::Completed:
      return "completed";
    case RunStatus::Interrupted:
      return "interrupted";
    case RunStatus::Diverged:
      return "diverged";
  }
  return "unknown";
}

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
