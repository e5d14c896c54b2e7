// The set-up check `spsph validate` and `spsph run` share beyond the case file's own rules
// (io/src/CaseSections*.cpp): the time step's stability, which needs the material's sound speed.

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

}  // namespace spsph
