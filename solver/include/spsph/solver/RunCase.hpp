#pragma once
// Runs a validated case: builds the particle sets, boundary constraints and solver from a
// CaseConfig, steps to the end time, and writes the output directory:
//   output.h5 + output.xmf   every output frame (ParaView opens the .xmf)
//   probes.csv               `time` then one column per probe, every step
//   checkpoint.h5            the state for --restart (with a checkpoint interval, or on a stop)
//   summary.json             run facts, metrics and how the run ended (status), written last
// Every file appears under its final name only when complete. A run can end three ways: completed,
// interrupted (SIGINT/SIGTERM: after the current step, with a checkpoint) or diverged (NaN/inf or
// a speed above the sound speed: stopped at once, the last good frame kept).

#include <spsph/io/CaseConfig.hpp>
#include <spsph/io/SummaryWriter.hpp>

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace spsph {

/// A case that parsed but cannot be run as configured (e.g. dt above the stability limit, a
/// method not available yet). The driver reports it like a case-file error (exit code 2).
class CaseSetupError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The output directory cannot be created or written (a path through a file, permissions, a full
/// disk). The driver reports it as a run-time failure (exit code 1).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What the checkpoint records about the case, so that `--restart` can rebuild it.
struct CaseText {
  std::string source;                  // path, or "<bundled>/NAME.toml"
  std::string text;                    // the case file's text
  std::vector<std::string> overrides;  // --set key=value, in order
};

struct RunOptions {
  std::filesystem::path output_directory;        // created if missing
  std::optional<double> end_time;                // overrides time.end_time
  std::optional<long> max_steps;                 // overrides time.max_steps (counted from t = 0)
  std::optional<double> checkpoint_interval;     // overrides output.checkpoint_interval [s]
  std::optional<std::filesystem::path> restart;  // continue from this checkpoint.h5
  bool overwrite = false;                        // replace a previous run's output in the directory
  CaseText case_text;                            // stored in checkpoints
  std::ostream* log = nullptr;                   // progress and messages (nullptr: silent)
  bool live_progress = false;                    // a single refreshed line (terminals) instead of log lines
  std::ostream* kernel_timers = nullptr;         // time the stepping loop kernel by kernel, report here
};

enum class RunStatus { Completed, Interrupted, Diverged };
const char* to_string(RunStatus status);

struct RunResult {
  io::RunSummary summary;
  std::filesystem::path output_directory;
  RunStatus status = RunStatus::Completed;
  int signal = 0;       // Interrupted: the signal that stopped the run (SIGINT, SIGTERM)
  std::string problem;  // Diverged: what went wrong, where and when
};

/// Throws CaseSetupError for unrunnable set-ups (before anything is written), io::CheckpointError
/// or io::CheckpointMismatch for a checkpoint that cannot be continued, OutputError when the output
/// cannot be written.
RunResult run_case(const io::CaseConfig& config, const RunOptions& options);

/// The time step the case would use [s] (fixed, or from the Courant number, Eq. (4.117)), after
/// the stability check; throws CaseSetupError like run_case would.
double case_time_step(const io::CaseConfig& config);

/// Throws CaseSetupError (naming the key) for a case the solvers cannot set up: a plastic model in
/// 1D, the inside approach on cell-centred blocks. `spsph validate` and `run_case` call it.
void check_case_supported(const io::CaseConfig& config);

/// Throws CaseSetupError (naming --end-time, --max-steps, time.end_time, time.output_interval,
/// --checkpoint-every or output.checkpoint_interval) unless the end time is finite and > 0, the
/// run's step count, end time / dt, fits a step counter (at most 1e15 steps), and the output and
/// checkpoint intervals are 0 or at least dt. `spsph validate`, `spsph
/// run` and `run_case` call it.
void check_run_length(const io::CaseConfig& config, const RunOptions& options);

/// Every set-up check run_case makes before it writes anything (the ones above, then the particle
/// sets, walls, simulation and probes built as run_case builds them), writing nothing. Throws
/// CaseSetupError. `spsph validate` calls it, so that a case it accepts also starts to run.
void check_case_set_up(const io::CaseConfig& config);

}  // namespace spsph
