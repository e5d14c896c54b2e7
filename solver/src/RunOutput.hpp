#pragma once
// The driver's view of a running simulation (solver/src only): output frames, probes, flow
// metrics, progress lines and the run summary, each in its own file. They read the simulation
// through Simulation / PhaseOutput only, so they are compiled once per dimension, whatever the
// method, material and kernel.

#include "CaseSetUp.hpp"

#include <spsph/core/FlowMetrics.hpp>
#include <spsph/io/FrameWriter.hpp>
#include <spsph/io/ProbeWriter.hpp>
#include <spsph/io/StateArchive.hpp>
#include <spsph/io/SummaryWriter.hpp>
#include <spsph/solver/Simulation.hpp>

#include <signal.h>

#include <array>
#include <chrono>
#include <deque>
#include <filesystem>
#include <iosfwd>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace spsph::setup {

/// Every particle set of the simulation as output frames: per phase its nodes (and stress-points),
/// then the walls' dummy nodes. The first phase's sets are `nodes` and `stress_points`.
template <int Dim>
std::vector<io::ParticleFrame> frames_of(Simulation<Dim, MS>& simulation,
                                         const std::vector<std::string>& phase_names = {});

/// The kinetic energy of the first phase's nodes, sum of m u^2 / 2 [J], the same to the last bit
/// for any thread count (kernels/DeterministicSum.hpp).
template <int Dim>
double kinetic_energy(Simulation<Dim, MS>& simulation, std::size_t phase = 0);

/// A state that has blown up: the first particle (lowest index, first phase first) whose
/// velocity is not finite or above its phase's sound speed, or whose stress is not finite.
struct Divergence {
  int phase = 0;
  std::string set;  // "nodes" or "stress_points"
  long particle = -1;
  std::string what;  // e.g. "node 12 of phase 0 has a non-finite velocity"
};
/// Checked after every step: one pass over the nodes (and the stress carriers), Min reductions.
template <int Dim>
std::optional<Divergence> find_divergence(Simulation<Dim, MS>& simulation);

/// SIGINT and SIGTERM while it lives: the first is recorded (received() returns it, the run stops
/// after the current step), a second ends the process at once. The previous handlers come back
/// when it is destroyed.
class StopSignals {
 public:
  StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  ~StopSignals();
  /// The signal received so far, or 0.
  int received() const;

 private:
  struct sigaction previous_int_ {
  }, previous_term_{};
};

/// The output directory, created and locked (flock on DIR/.spsph.lock) for the lifetime of the
/// run, so a second run into it is refused instead of mixing files.
class OutputDirectory {
 public:
  enum class Start {
    Fresh,      // refuse (CaseSetupError) if it holds a run's output
    Overwrite,  // remove a previous run's files first
    Continue,   // a restart continues the files in it
  };
  /// Throws OutputError if it cannot be created or written, CaseSetupError if another run holds
  /// it or (Fresh) it holds a previous run's output.
  OutputDirectory(const std::filesystem::path& directory, Start start);
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;
  ~OutputDirectory();
  const std::filesystem::path& path() const { return directory_; }

 private:
  void remove_run_files();
  void release();
  std::filesystem::path directory_;
  int lock_fd_ = -1;
};

/// probes.csv: each [[probe]] samples one field at the particle of its set nearest to its point at
/// t = 0, every step; and the per-probe statistics of summary.json.
template <int Dim>
class ProbeRecorder {
 public:
  /// Picks the probes' particles; throws CaseSetupError for a probe that cannot be sampled.
  ProbeRecorder(const io::CaseConfig& config, Simulation<Dim, MS>& simulation, std::ostream* log);
  /// Starts probes.csv in `directory` (after every set-up check passed); a restarted run continues
  /// the probes.csv of `continued` (the checkpoint's directory) with the rows up to the checkpoint.
  void open(const std::filesystem::path& directory, const std::optional<std::filesystem::path>& continued);
  /// Checkpoints: the statistics so far and the number of rows written.
  void archive_state(io::StateArchive& archive);
  /// Gathers the probes from the current state and appends a row.
  void record(Simulation<Dim, MS>& simulation);
  void close() { writer_->close(); }
  void add_to(io::RunSummary& summary, const io::CaseConfig& config) const;

 private:
  struct Group {  // the probes of one particle set of one phase, gathered together on the device
    std::size_t phase = 0;
    bool on_points = false;            // the phase's stress-points, else its nodes
    bool needs_interpolation = false;  // a node stress / eps_p probe in Stress-Particle SPH
    std::vector<std::size_t> slot;     // column of each in the CSV row
    std::vector<int> host_particle, host_code;
    IndexField<MS> particle, code;
    Kokkos::View<double*, MS> values;
  };
  std::vector<Group> groups_;
  std::vector<std::string> names_;
  std::optional<io::ProbeWriter> writer_;
  std::size_t rows_ = 0;  // restored from a checkpoint: rows to keep
  std::vector<double> row_, min_, max_, last_, first_nonzero_;
};

/// flow.csv (time, kinetic_energy, front_x, max_height, fracture_gaps at every frame),
/// free_surface.csv (time, x, height per dx-wide bin at every frame), and the summary metrics of
/// core/FlowMetrics.hpp: run-out, stop time (kinetic energy below 1e-3 of its peak), fracture count.
class FlowTracker {
 public:
  /// The metrics of the phase numbered `phase`: in flow`suffix`.csv and free_surface`suffix`.csv, checkpointed
  /// under flow`suffix`/, and in the summary with `prefix` (empty for a single phase). With a window, flow.csv
  /// also holds the flow height, node count and peak u_x of the nodes in it, and the peak u_x of all.
  FlowTracker(double dx, std::size_t phase, std::string suffix, std::string prefix,
              std::optional<std::array<double, 2>> window);
  std::size_t phase() const { return phase_; }
  /// Starts flow.csv and free_surface.csv in `directory`, or continues those of `continued` (a
  /// restart: the checkpoint's directory) with the rows up to the checkpoint.
  void open(const std::filesystem::path& directory, const std::optional<std::filesystem::path>& continued);
  /// Checkpoints: every running metric, the last profile and the rows written.
  void archive_state(io::StateArchive& archive);
  /// Every step: the kinetic energy's peak and the stop time.
  void track_energy(double time, double kinetic);
  /// Every frame: positions and velocities as x0, y0, x1, y1, ...
  void record_frame(double time, const std::vector<double>& xy, const std::vector<double>& uv);
  void close();
  void add_to(io::RunSummary& summary) const;

 private:
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double dx_;
  std::size_t phase_;
  std::string suffix_, prefix_;  // suffix_: "" (one phase) or "_<phase>"
  std::optional<std::array<double, 2>> window_;
  std::optional<io::ProbeWriter> flow_, surface_;
  std::size_t flow_rows_ = 0, surface_rows_ = 0;  // restored from a checkpoint: rows to keep
  FreeSurfaceProfile profile_;
  double kinetic_ = 0, peak_ = 0, peak_time_ = nan, stop_time_ = nan;
  double front_ = nan, initial_front_ = nan, fracture_time_ = nan, clumping_time_ = nan;
  long gaps_ = 0, max_gaps_ = 0, clumped_ = 0, max_clumped_ = 0;
  double peak_velocity_x_ = nan, peak_velocity_x_time_ = nan, window_arrival_ = nan;
};

/// The flow trackers of a 2D case: one per phase whose nodes move (flow.csv for a single phase,
/// flow_<phase>.csv for each phase of a multi-phase case); none in 1D and 3D.
std::deque<FlowTracker> flow_trackers(const io::CaseConfig& config, int dim);

/// The progress line: on a terminal a line refreshed every 0.5 s; into a log (batch jobs) a
/// flushed line every 5 % of the steps and at least every minute.
class ProgressReporter {
 public:
  /// Steps are counted from `first_step` (0, or the checkpoint's step) to `total_steps`.
  ProgressReporter(std::ostream* log, bool live, long first_step, long total_steps, std::size_t nodes);
  void report(long step, double time);
  /// Ends a live line (before other messages).
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  std::ostream* log_;
  bool live_, line_open_ = false;
  long first_, total_, next_percent_step_;
  std::size_t nodes_;
  Clock::time_point start_, last_;
};

std::string format_duration(double seconds);
/// "standard_sph", or the stress-point approach, configuration, transfer, CSPM and motion.
std::string method_description(const io::CaseConfig& config);

/// summary.json's run facts and the generic metrics of the end state (kinetic energy, maximum
/// displacement and plastic strain, momentum, sigma_yy roughness). The throughput is of the
/// `steps_timed` steps this process ran in `wall_seconds` (fewer than steps() after a restart).
template <int Dim>
io::RunSummary run_summary(const io::CaseConfig& config, Simulation<Dim, MS>& simulation, double wall_seconds,
                           long steps_timed);

}  // namespace spsph::setup
