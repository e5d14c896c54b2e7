#pragma once
// The driver's view of a running simulation (solver/src only): output frames, probes, flow
// metrics, progress lines and the run summary, each in its own file. They read the simulation
// through Simulation / PhaseOutput only, so they are compiled once per dimension, whatever the
// method, material and kernel.

#include "CaseSetUp.hpp"

#include <spsph/core/FlowMetrics.hpp>
#include <spsph/io/FrameWriter.hpp>
#include <spsph/io/ProbeWriter.hpp>
#include <spsph/io/SummaryWriter.hpp>
#include <spsph/solver/Simulation.hpp>

#include <chrono>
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
std::vector<io::ParticleFrame> frames_of(Simulation<Dim, MS>& simulation);

/// The kinetic energy of the first phase's nodes, sum of m u^2 / 2 [J].
template <int Dim>
double kinetic_energy(Simulation<Dim, MS>& simulation);

/// probes.csv: each [[probe]] samples one field at the particle of its set nearest to its point at
/// t = 0, every step; and the per-probe statistics of summary.json.
template <int Dim>
class ProbeRecorder {
 public:
  /// Picks the probes' particles; throws CaseSetupError for a probe that cannot be sampled.
  ProbeRecorder(const io::CaseConfig& config, Simulation<Dim, MS>& simulation, std::ostream* log);
  /// Starts probes.csv in `directory` (after every set-up check passed).
  void open(const std::filesystem::path& directory);
  /// Gathers the probes from the current state and appends a row.
  void record(Simulation<Dim, MS>& simulation);
  void close() { writer_->close(); }
  void add_to(io::RunSummary& summary, const io::CaseConfig& config) const;

 private:
  struct Group {                    // the probes of one particle set, gathered together on the device
    std::vector<std::size_t> slot;  // column of each in the CSV row
    IndexField<MS> particle, code;
    Kokkos::View<double*, MS> values;
  };
  Group nodes_, points_;
  bool needs_interpolation_ = false;  // a node stress / eps_p probe in Stress-Particle SPH
  std::vector<std::string> names_;
  std::optional<io::ProbeWriter> writer_;
  std::vector<double> row_, min_, max_, last_, first_nonzero_;
};

/// flow.csv (time, kinetic_energy, front_x, max_height, fracture_gaps at every frame),
/// free_surface.csv (time, x, height per dx-wide bin at every frame), and the summary metrics of
/// core/FlowMetrics.hpp: run-out, stop time (kinetic energy below 1e-3 of its peak), fracture count.
class FlowTracker {
 public:
  FlowTracker(const std::filesystem::path& directory, double dx);
  /// Every step: the kinetic energy's peak and the stop time.
  void track_energy(double time, double kinetic);
  /// Every frame: positions as x0, y0, x1, y1, ...
  void record_frame(double time, const std::vector<double>& xy);
  void close();
  void add_to(io::RunSummary& summary) const;

 private:
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double dx_;
  io::ProbeWriter flow_, surface_;
  FreeSurfaceProfile profile_;
  double kinetic_ = 0, peak_ = 0, peak_time_ = nan, stop_time_ = nan;
  double front_ = nan, initial_front_ = nan, fracture_time_ = nan, clumping_time_ = nan;
  long gaps_ = 0, max_gaps_ = 0, clumped_ = 0, max_clumped_ = 0;
};

/// The progress line: every 10 s into a log, or a refreshed line on a terminal.
class ProgressReporter {
 public:
  ProgressReporter(std::ostream* log, bool live, long total_steps, std::size_t nodes);
  void report(long steps_done, double time);

 private:
  using Clock = std::chrono::steady_clock;
  std::ostream* log_;
  bool live_;
  long total_;
  std::size_t nodes_;
  Clock::time_point start_, last_;
};

std::string format_duration(double seconds);
/// "standard_sph", or the stress-point approach, configuration, transfer, CSPM and motion.
std::string method_description(const io::CaseConfig& config);

/// summary.json's run facts and the generic metrics of the end state (kinetic energy, maximum
/// displacement and plastic strain, momentum, sigma_yy roughness).
template <int Dim>
io::RunSummary run_summary(const io::CaseConfig& config, Simulation<Dim, MS>& simulation, double wall_seconds);

}  // namespace spsph::setup
