#pragma once
// Runs a validated case: builds the particle sets, boundary constraints and solver from a
// CaseConfig, steps to the end time, and writes the output directory:
//   output.h5 + output.xmf   every output frame (ParaView opens the .xmf)
//   probes.csv               `time` then one column per probe, every step
//   summary.json             run facts and metrics, written last
// Every file appears under its final name only when complete.

#include <spsph/io/CaseConfig.hpp>
#include <spsph/io/SummaryWriter.hpp>

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <stdexcept>

namespace spsph {

/// A case that parsed but cannot be run as configured (e.g. dt above the stability limit, a
/// method not available yet). The driver reports it like a case-file error (exit code 2).
class CaseSetupError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunOptions {
  std::filesystem::path output_directory;  // created if missing
  std::optional<double> end_time;          // overrides time.end_time
  std::optional<long> max_steps;           // overrides time.max_steps
  std::ostream* log = nullptr;             // progress and messages (nullptr: silent)
  bool live_progress = false;              // a single refreshed line (terminals) instead of log lines
};

struct RunResult {
  io::RunSummary summary;
  std::filesystem::path output_directory;
};

/// Throws CaseSetupError for unrunnable set-ups (before anything is written).
RunResult run_case(const io::CaseConfig& config, const RunOptions& options);

/// The time step the case would use [s] (fixed, or from the Courant number, Eq. (4.117)), after
/// the stability check; throws CaseSetupError like run_case would.
double case_time_step(const io::CaseConfig& config);

/// Throws CaseSetupError (naming the key) for a case the solvers cannot set up: a plastic model in
/// 1D, the inside approach on cell-centred blocks. `spsph validate` and `run_case` call it.
void check_case_supported(const io::CaseConfig& config);

/// Throws CaseSetupError (naming --end-time, --max-steps or time.end_time) unless the end time is
/// finite and > 0 and the run's step count, end time / dt, fits a step counter (at most 1e15
/// steps). `spsph validate`, `spsph run` and `run_case` call it.
void check_run_length(const io::CaseConfig& config, const RunOptions& options);

/// Every set-up check run_case makes before it writes anything (the ones above, then the particle
/// sets, walls, simulation and probes built as run_case builds them), writing nothing. Throws
/// CaseSetupError. `spsph validate` calls it, so that a case it accepts also starts to run.
void check_case_set_up(const io::CaseConfig& config);

}  // namespace spsph
