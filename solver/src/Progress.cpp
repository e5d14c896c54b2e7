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

ProgressReporter::ProgressReporter(std::ostream* log, bool live, long total_steps, std::size_t nodes)
    : log_(log), live_(live), total_(total_steps), nodes_(nodes), start_(Clock::now()), last_(start_) {}

void ProgressReporter::report(long steps_done, double time) {
  if (!log_) return;
  const auto now = Clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  const bool done = steps_done == total_;
  if (!(since > (live_ ? 0.25 : 10.0) || done)) return;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = steps_done / std::max(elapsed, 1e-9);
  std::ostringstream line;
  line << "step " << steps_done << "/" << total_ << "  t = " << std::setprecision(6) << time << " s  " << std::fixed
       << std::setprecision(1) << 100.0 * steps_done / total_ << "%  ETA "
       << format_duration((total_ - steps_done) / rate) << "  " << std::scientific << std::setprecision(2)
       << rate * static_cast<double>(nodes_) << " node-steps/s";
  if (live_)
    *log_ << "\r" << line.str() << (done ? "\n" : "") << std::flush;
  else
    *log_ << line.str() << "\n";
  last_ = now;
}

namespace {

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
  const auto& sp = config.stress_points;
  return std::string("stress_particle_sph, ") + io::to_string(sp.approach) + " " + sp.configuration + ", " +
         io::to_string(sp.transfer) + " transfer" +
         (config.method.cspm ? std::string(", CSPM (") + io::to_string(sp.cspm) + ")" : std::string()) +
         (config.method.update_positions ? std::string(", stress-points ") + io::to_string(sp.motion) : std::string()) +
         (stress_points_move_with_xsph(config) ? std::string(" (XSPH)") : std::string());
}

}  // namespace spsph::setup
