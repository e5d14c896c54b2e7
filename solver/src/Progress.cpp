// Progress lines and the one-line method description of the run log and summary.

#include "RunOutput.hpp"

#include <spsph/io/Names.hpp>

#include <algorithm>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace spsph::setup {

std::string format_duration(double seconds) {
  std::ostringstream s;
  if (seconds < 60)
    s << std::fixed << std::setprecision(1) << seconds << " s";
  else
    s << static_cast<long>(seconds) / 60 << " min " << static_cast<long>(seconds) % 60 << " s";
  return s.str();
}

ProgressReporter::ProgressReporter(std::ostream* log, bool live, long first_step, long total_steps, std::size_t nodes)
    : log_(log),
      live_(live),
      first_(first_step),
      total_(total_steps),
      next_percent_step_(first_step),
      nodes_(nodes),
      start_(Clock::now()),
      last_(start_) {}

void ProgressReporter::report(long step, double time) {
  if (!log_ || total_ <= first_) return;
  const auto now = Clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  const bool done = step == total_;
  // A log file is read while the job runs: a line every 5 % (and every minute), each flushed.
  const bool due = live_ ? since > 0.5 : (step >= next_percent_step_ || since > 60.0);
  if (!(due || done)) return;
  if (!live_)
    while (next_percent_step_ <= step) next_percent_step_ += std::max<long>(1, (total_ - first_) / 20);
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = static_cast<double>(step - first_) / std::max(elapsed, 1e-9);
  std::ostringstream line;
  line << "step " << step << "/" << total_ << "  t = " << std::setprecision(6) << time << " s  " << std::fixed
       << std::setprecision(1) << 100.0 * static_cast<double>(step) / static_cast<double>(total_) << "%  ETA "
       << format_duration(static_cast<double>(total_ - step) / std::max(rate, 1e-300)) << "  " << std::scientific
       << std::setprecision(2) << rate * static_cast<double>(nodes_) << " node-steps/s";
  if (live_) {
    *log_ << "\r" << line.str() << (done ? "\n" : "") << std::flush;
    line_open_ = !done;
  } else
    *log_ << line.str() << std::endl;
  last_ = now;
}

void ProgressReporter::finish() {
  if (log_ && line_open_) *log_ << "\n" << std::flush;
  line_open_ = false;
}

namespace {

std::string format_number(double value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

/// Stress-points of motion (D)/(E) that take the nodes' XSPH moves (stress_points.xsph).
bool stress_points_move_with_xsph(const io::CaseConfig& config) {
  const auto motion = config.stress_points.motion;
  return config.method.xsph_epsilon > 0 && config.stress_points.xsph &&
         (motion == io::StressPointMotionRule::InterpolatedVelocity ||
          motion == io::StressPointMotionRule::ConcentrationCriterion);
}

}  // namespace

std::string method_description(const io::CaseConfig& config) {
  if (config.method.method == io::Method::StandardSph) return "standard_sph";
  if (config.method.method == io::Method::WeaklyCompressibleSph)
    return "wcsph, Tait c0 = " + format_number(config.material.sound_speed) + " m/s";
  const auto& sp = config.stress_points;
  return std::string("stress_particle_sph, ") + io::to_string(sp.approach) + " " + sp.configuration + ", " +
         io::to_string(sp.transfer) + " transfer" +
         (config.method.cspm ? std::string(", CSPM (") + io::to_string(sp.cspm) + ")" : std::string()) +
         (config.method.update_positions ? std::string(", stress-points ") + io::to_string(sp.motion) : std::string()) +
         (stress_points_move_with_xsph(config) ? std::string(" (XSPH)") : std::string());
}

}  // namespace spsph::setup
