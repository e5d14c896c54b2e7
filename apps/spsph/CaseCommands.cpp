#include "CaseCommands.hpp"

#include "BundledCases.hpp"

#include <spsph/core/BuildInfo.hpp>
#include <spsph/io/CaseFile.hpp>
#include <spsph/io/CheckpointFile.hpp>
#include <spsph/io/Names.hpp>
#include <spsph/solver/RunCase.hpp>

#include <Kokkos_Core.hpp>

#include <unistd.h>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>
#include <utility>

namespace spsph::app {

const BundledCase* find_bundled_case(const std::string& name) {
  for (const auto& c : bundled_cases())
    if (name == c.name) return &c;
  return nullptr;
}

namespace {

/// Exit codes: 0 success, 1 run-time failure, 2 bad input (case file, options, checkpoint),
/// 3 the run diverged; interrupted runs exit 128 + the signal (130 SIGINT, 143 SIGTERM).
constexpr int exit_bad_input = 2;
constexpr int exit_failure = 1;
constexpr int exit_diverged = 3;

/// The case's text as read (stored in checkpoints, so that --restart can rebuild it).
CaseText case_text_of(const RunCommandOptions& options) {
  const std::string name = options.case_path.empty() ? default_case_name : options.case_path;
  if (std::filesystem::exists(name)) {
    std::ifstream in(name, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return {name, text.str(), options.overrides};
  }
  if (const BundledCase* bundled = find_bundled_case(name))
    return {std::string("<bundled>/") + bundled->name + ".toml", bundled->text, options.overrides};
  throw io::CaseError(name, "", 0, "no such case file, and no bundled case of that name (see `spsph cases`)");
}

/// The case of a text: its name defaults to the file stem (bundled: the bundled name).
io::CaseConfig parse_case_text(const CaseText& text) {
  auto config = io::parse_case_string(text.text, text.source, text.overrides);
  const std::string bundled = "<bundled>/";
  if (text.source.rfind(bundled, 0) == 0 && config.name.empty())
    config.name = std::filesystem::path(text.source.substr(bundled.size())).stem().string();
  return config;
}

io::CaseConfig load_case(const RunCommandOptions& options) {
  const std::string name = options.case_path.empty() ? default_case_name : options.case_path;
  if (std::filesystem::exists(name)) return io::parse_case_file(name, options.overrides);
  return parse_case_text(case_text_of(options));
}

/// The keys a restart may change with --set: what acts only from now on and keeps the state's
/// meaning (the thesis settles the debris flow's reservoir once, then runs each variant from that
/// state with or without drag). Particle sets, materials, methods, walls and the time step may not
/// change: the stored state would mean something else.
const std::vector<std::string>& keys_a_restart_may_change() {
  static const std::vector<std::string> keys = {"time.end_time",
                                                "time.output_interval",
                                                "time.max_steps",
                                                "output.checkpoint_interval",
                                                "coupling.drag",
                                                "coupling.drag_start_time",
                                                "coupling.terminal_velocity",
                                                "coupling.particle_reynolds",
                                                "coupling.min_water_fraction"};
  return keys;
}

/// --set KEY=VALUE on a restart: KEY must be one of keys_a_restart_may_change.
void check_restart_override(const std::string& text) {
  const std::string key = text.substr(0, text.find('='));
  for (const auto& k : keys_a_restart_may_change())
    if (key == k) return;
  const std::string gate = "].remove_at";  // wall[N].remove_at: when a gate opens
  if (key.rfind("wall[", 0) == 0 && key.size() > gate.size() &&
      key.compare(key.size() - gate.size(), gate.size(), gate) == 0)
    return;
  std::string allowed;
  for (const auto& k : keys_a_restart_may_change()) allowed += (allowed.empty() ? "" : ", ") + k;
  allowed += ", wall[N].remove_at";
  throw io::CheckpointMismatch("--set " + key + ": a restart continues the stored state, so only settings that act " +
                               "from now on may change (" + allowed + ")");
}

/// The case of a restart: the one stored in the checkpoint, or the one given, which must be the
/// same text with the same overrides. --set (without a case) adds overrides of the keys a restart
/// may change; they are stored with the next checkpoint.
std::pair<io::CaseConfig, CaseText> restart_case(const RunCommandOptions& options) {
  const io::CheckpointReader checkpoint(options.restart);
  const auto& info = checkpoint.info();
  CaseText stored{info.case_source, info.case_text, info.case_overrides};
  if (options.case_path.empty())
    for (const auto& text : options.overrides) {
      check_restart_override(text);
      stored.overrides.push_back(text);
    }
  if (!options.case_path.empty()) {
    const CaseText given = case_text_of(options);
    if (given.text != stored.text || given.overrides != stored.overrides)
      throw io::CheckpointMismatch("it was written by a run of " + stored.source +
                                   (stored.overrides.empty() ? std::string() : " with other --set overrides") +
                                   ", not of this case" + (given.text == stored.text ? " and overrides" : "") +
                                   " (leave out the case to continue the stored one)");
  }
  if (info.spsph_version != build_info().spsph_version)
    throw io::CheckpointError("it was written by spsph " + info.spsph_version + ", this is spsph " +
                              build_info().spsph_version + " (results would not continue exactly)");
  return {parse_case_text(stored), stored};
}

std::string describe(const io::CaseConfig& c) {
  std::size_t nodes = 0;
  bool clipped = false;  // a top_surface or annulus keeps only part of a block's lattice
  for (const auto& b : c.blocks) {
    std::size_t n = 1;
    for (int d = 0; d < c.dim; ++d) n *= static_cast<std::size_t>(b.count[d]);
    nodes += n;
    clipped = clipped || b.has_top_surface || b.has_annulus;
  }
  std::ostringstream s;
  s << c.dim << "D, " << (clipped ? "at most " : "") << nodes << " nodes" << (clipped ? " (clipped blocks)" : "")
    << ", dx = " << c.dx << " m, " << io::to_string(c.material.model) << ", " << io::to_string(c.method.method)
    << ", end time " << c.time.end_time << " s";
  return s.str();
}

}  // namespace

int run_validate(const RunCommandOptions& options, std::ostream& out, std::ostream& err) {
  try {
    const auto config = load_case(options);
    check_case_set_up(config);  // everything run checks before it writes, nothing written
    const double dt = case_time_step(config);
    out << config.source << ": ok (" << describe(config) << ", dt = " << dt << " s)\n";
    return 0;
  } catch (const io::CaseError& e) {
    err << "error: " << e.what() << "\n";
  } catch (const CaseSetupError& e) {
    err << "error: " << e.what() << "\n";
  } catch (const std::exception& e) {
    // A set-up failure no case check foresaw: a missing check, reported as a failure, not bad input.
    err << "error: the set-up failed: " << e.what() << "\n";
    return exit_failure;
  }
  return exit_bad_input;
}

namespace {

/// The message and exit code of a failed `spsph run`, from the exception in flight: bad input
/// (case, options, checkpoint, a busy or used directory) is 2, a run that failed is 1.
int report_run_failure(std::ostream& err, const RunCommandOptions& options, const std::filesystem::path& out_dir) {
  try {
    throw;
  } catch (const io::CaseError& e) {
    err << "error: " << e.what() << "\n";
  } catch (const CaseSetupError& e) {
    err << "error: " << e.what() << "\n";
  } catch (const io::CheckpointError& e) {
    err << "error: --restart " << e.what() << "\n";
  } catch (const io::CheckpointMismatch& e) {
    err << "error: --restart '" << options.restart << "': " << e.what() << "\n";
  } catch (const OutputError& e) {
    err << "error: " << e.what() << "\n";
    return exit_failure;
  } catch (const std::exception& e) {
    if (out_dir.empty())  // before the run started: a set-up failure no case check foresaw
      err << "error: the set-up failed: " << e.what() << "\n";
    else
      err << "error: run failed: " << e.what() << " (no complete output was left in " << out_dir.string() << ")\n";
    return exit_failure;
  }
  return exit_bad_input;
}

}  // namespace

int run_run(const RunCommandOptions& options, std::ostream& out, std::ostream& err) {
  RunOptions run;
  run.end_time = options.end_time;
  run.max_steps = options.max_steps;
  run.checkpoint_interval = options.checkpoint_every;
  run.overwrite = options.overwrite;
  run.log = options.quiet ? nullptr : &out;
  run.live_progress = !options.quiet && isatty(STDOUT_FILENO);
  run.kernel_timers = options.timers ? &out : nullptr;
  try {
    io::CaseConfig config;
    if (options.restart.empty()) {
      run.case_text = case_text_of(options);
      config = load_case(options);
    } else {
      std::tie(config, run.case_text) = restart_case(options);
      run.restart = std::filesystem::path(options.restart);
    }
    check_case_supported(config);
    case_time_step(config);
    check_run_length(config, run);
    if (options.checkpoint_every && !(*options.checkpoint_every > 0 && std::isfinite(*options.checkpoint_every)))
      throw CaseSetupError("--checkpoint-every: must be a finite time > 0 [s]");
    // A restart continues in the checkpoint's directory unless --out names another.
    if (!options.output_directory.empty())
      run.output_directory = options.output_directory;
    else if (!options.restart.empty())
      run.output_directory = std::filesystem::absolute(options.restart).parent_path();
    else
      run.output_directory = std::filesystem::path("out") / config.name;
    const RunResult result = run_case(config, run);
    switch (result.status) {
      case RunStatus::Completed:
        return 0;
      case RunStatus::Interrupted:
        return 128 + result.signal;
      case RunStatus::Diverged:
        err << "error: the run diverged at " << result.problem << " (summary.json has \"status\": \"diverged\")\n";
        return exit_diverged;
    }
    return exit_failure;
  } catch (...) {
    return report_run_failure(err, options, run.output_directory);
  }
}

int run_cases(std::ostream& out) {
  out << "bundled cases (run one with `spsph run NAME`; the default is " << default_case_name << "):\n";
  for (const auto& c : bundled_cases()) {
    std::string summary;
    try {
      const auto config = io::parse_case_string(c.text, c.name);
      summary = describe(config);
    } catch (const std::exception& e) {
      summary = std::string("invalid: ") + e.what();
    }
    // First comment line of the file, as a title.
    std::string title;
    std::istringstream lines(c.text);
    std::string line;
    while (std::getline(lines, line))
      if (line.rfind("# ", 0) == 0) {
        title = line.substr(2);
        break;
      }
    out << "  " << c.name << "\n      " << title << "\n      " << summary << "\n";
  }
  return 0;
}

}  // namespace spsph::app
