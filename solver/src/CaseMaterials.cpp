// Materials and the settings every phase shares, from a case.

#include "CaseSetUp.hpp"

#include <algorithm>

namespace spsph::setup {

LinearElastic make_elastic(const io::MaterialConfig& m) {
  LinearElastic e;
  e.young_modulus = m.young_modulus;
  e.poisson_ratio = m.poisson_ratio;
  return e;
}

double sound_speed(const io::CaseConfig& config) {
  const double material = config.material.model == io::MaterialModel::Water
                              ? config.material.sound_speed
                              : make_elastic(config.material).sound_speed(config.material.density);
  return std::max(material, config.method.av_sound_speed);
}

double smoothing_length(const io::CaseConfig& config) { return config.method.h_over_dx * config.dx; }

template <int Dim>
void set_common_settings(const io::CaseConfig& config, SphSettings<Dim>& settings) {
  settings.dt = case_time_step(config);
  settings.smoothing_length = smoothing_length(config);
  settings.av_alpha = config.method.av_alpha;
  settings.av_beta = config.method.av_beta;
  settings.av_sound_speed = config.method.av_sound_speed;
  settings.damping = config.method.damping;
  for (int d = 0; d < Dim; ++d) settings.gravity[d] = config.gravity.acceleration[d];
  settings.gravity_ramp_time = config.gravity.ramp_time;
  settings.update_positions = config.method.update_positions;
  settings.xsph_epsilon = config.method.xsph_epsilon;
  settings.lattice_spacing = config.dx;
  settings.continuity_density = config.method.density == io::DensityMode::Continuity;
}

template void set_common_settings<1>(const io::CaseConfig&, SphSettings<1>&);
template void set_common_settings<2>(const io::CaseConfig&, SphSettings<2>&);
template void set_common_settings<3>(const io::CaseConfig&, SphSettings<3>&);

}  // namespace spsph::setup
