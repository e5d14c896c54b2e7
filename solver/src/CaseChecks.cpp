// The set-up checks `spsph validate` and `spsph run` share: the time step's stability and the
// method combinations this build cannot run.

#include "CaseSetUp.hpp"

#include <sstream>
#include <string>

namespace spsph {

double case_time_step(const io::CaseConfig& config) {
  const double c = setup::sound_speed(config), h = setup::smoothing_length(config);
  const double limit = h / c;  // Courant number 1, Eq. (4.117)
  if (!config.time.dt) return config.time.courant * h / c;
  const double dt = *config.time.dt;
  const double courant = c * dt / h;
  if (courant > 1 && !config.time.force_dt) {
    std::ostringstream msg;
    msg << config.source << ": time.dt: " << dt << " s gives a Courant number c dt / h = " << courant
        << " > 1 (c = " << c << " m/s, h = " << h << " m; stable dt <= " << limit
        << " s); lower it or set time.force_dt = true";
    throw CaseSetupError(msg.str());
  }
  return dt;
}

void check_case_supported(const io::CaseConfig& config) {
  if (config.method.method != io::Method::StressParticleSph) return;
  auto refuse = [&](const std::string& key, const std::string& problem) {
    throw CaseSetupError(config.source + ": " + key + ": " + problem);
  };
  const auto& me = config.method;
  if (me.density == io::DensityMode::Continuity)
    refuse("method.density", "stress_particle_sph supports constant density only (as in every thesis case)");
  if (config.stress_points.approach == io::StressPointApproach::Inside)
    for (std::size_t b = 0; b < config.blocks.size(); ++b)
      if (config.blocks[b].placement != io::Placement::NodeCentred)
        refuse("block[" + std::to_string(b) + "].placement",
               "the inside approach puts stress-points in the quads between nodes and needs node_centred blocks");
}

}  // namespace spsph
