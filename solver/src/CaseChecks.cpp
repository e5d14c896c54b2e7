// The set-up checks `spsph validate` and `spsph run` share beyond the case file's own rules
// (io/src/CaseSections*.cpp): the time step's stability, which needs the material's sound speed,
// and the combinations the solvers cannot set up (a plastic model in 1D, the inside approach on
// cell-centred blocks).

#include "CaseSetUp.hpp"

#include <spsph/io/Names.hpp>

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
  if (config.dim == 1 && config.material.model != io::MaterialModel::LinearElastic)
    throw CaseSetupError(config.source + ": material.model: \"" + io::to_string(config.material.model) +
                         "\" is not available in 1D (1D bars are linear elastic, uniaxial stress)");
  if (config.method.method != io::Method::StressParticleSph ||
      config.stress_points.approach != io::StressPointApproach::Inside)
    return;
  for (std::size_t b = 0; b < config.blocks.size(); ++b)
    if (config.blocks[b].placement != io::Placement::NodeCentred)
      throw CaseSetupError(config.source + ": block[" + std::to_string(b) +
                           "].placement: the inside approach puts stress-points in the quads between nodes and needs "
                           "node_centred blocks");
}

}  // namespace spsph
