// Case-file section [method]: the SPH variant, kernel, density treatment and the optional
// stabilisation terms (artificial viscosity, artificial stress, particle shifting).

#include "CaseSections.hpp"

#include <spsph/io/Names.hpp>

namespace spsph::io::detail {

namespace {

/// Signal speeds beyond 1e5 m/s are mistyped numbers: sound is at most 2e4 m/s in any solid.
constexpr double kMaxSoundSpeed = 1e5;
constexpr const char* kMaxSoundSpeedWhy = " m/s (sound is at most 2e4 m/s in any solid)";

void read_stabilisation(Section& s, MethodConfig& m) {
  Reader& r = s.reader();
  if (const toml::table* av = s.table("artificial_viscosity")) {
    Section a(r, *av, "method.artificial_viscosity", {"alpha", "beta", "sound_speed"});
    m.av_alpha = a.number("alpha", 0.0);
    m.av_beta = a.number("beta", 0.0);
    m.av_sound_speed = a.number("sound_speed", 0.0);
  }
  if (const toml::table* as = s.table("artificial_stress")) {
    Section a(r, *as, "method.artificial_stress", {"epsilon", "exponent"});
    m.artificial_stress.enabled = true;
    m.artificial_stress.epsilon = a.number("epsilon", m.artificial_stress.epsilon);
    m.artificial_stress.exponent = a.number("exponent", m.artificial_stress.exponent);
  }
  if (const toml::table* ps = s.table("particle_shifting")) {
    Section a(r, *ps, "method.particle_shifting", {"coefficient", "max_shift"});
    m.particle_shifting.enabled = true;
    m.particle_shifting.coefficient = a.number("coefficient", m.particle_shifting.coefficient);
    m.particle_shifting.max_shift = a.number("max_shift", m.particle_shifting.max_shift);
  }
}

void check_stabilisation(const CaseConfig& c, const Checker& check) {
  const MethodConfig& me = c.method;
  if (me.artificial_stress.enabled) {
    if (me.method != Method::StandardSph)
      check.fail("method.artificial_stress", "is a Standard SPH treatment (Stress-Particle SPH needs none)");
    if (c.dim != 2) check.fail("method.artificial_stress", "is implemented in 2D only");
    check.positive("method.artificial_stress.epsilon", me.artificial_stress.epsilon);
    check.positive("method.artificial_stress.exponent", me.artificial_stress.exponent);
  }
  if (me.particle_shifting.enabled) {
    if (me.method != Method::StandardSph)
      check.fail("method.particle_shifting", "is implemented for Standard SPH only");
    if (c.dim != 2) check.fail("method.particle_shifting", "is implemented in 2D only");
    if (!me.update_positions) check.fail("method.particle_shifting", "needs method.update_positions = true");
    check.positive("method.particle_shifting.coefficient", me.particle_shifting.coefficient);
    check.in_closed("method.particle_shifting.max_shift", me.particle_shifting.max_shift, 0.0, 1.0);
  }
}

}  // namespace

MethodConfig read_method(Section& top) {
  MethodConfig m;
  const toml::table* t = top.table("method");
  if (!t) return m;
  Section s(top.reader(), *t, "method",
            {"name", "kernel", "h_over_dx", "density", "cspm", "update_positions", "xsph_epsilon", "damping",
             "artificial_viscosity", "artificial_stress", "particle_shifting"});
  if (const auto n = s.choice("name", kMethodNames)) m.method = *n;
  m.kernel = s.string("kernel").value_or(m.kernel);
  m.h_over_dx = s.number("h_over_dx", m.h_over_dx);
  if (const auto d = s.choice("density", kDensityModeNames)) m.density = *d;
  m.cspm = s.boolean("cspm", m.cspm);
  // Stress-Particle SPH keeps positions fixed unless the case moves them (the small-displacement
  // cases of Chapter 5 are its default).
  if (m.method == Method::StressParticleSph) m.update_positions = false;
  m.update_positions = s.boolean("update_positions", m.update_positions);
  m.xsph_epsilon = s.number("xsph_epsilon", m.xsph_epsilon);
  m.damping = s.number("damping", m.damping);
  read_stabilisation(s, m);
  return m;
}

void check_method(const CaseConfig& c, const Checker& check) {
  const MethodConfig& me = c.method;
  if (!find_name(kKernelNames, me.kernel))
    check.fail("method.kernel", expected_one_of(name_list(kKernelNames), me.kernel));
  check.in_closed("method.h_over_dx", me.h_over_dx, 0.5, 3.0);
  check.in_closed("method.xsph_epsilon", me.xsph_epsilon, 0.0, 1.0);
  check.non_negative("method.damping", me.damping);
  check.non_negative("method.artificial_viscosity.alpha", me.av_alpha);
  check.magnitude_at_most("method.artificial_viscosity.alpha", me.av_alpha, 10, " (the literature uses 0.01 to 2)");
  check.non_negative("method.artificial_viscosity.beta", me.av_beta);
  check.magnitude_at_most("method.artificial_viscosity.beta", me.av_beta, 10, " (the literature uses 0 to 2)");
  check.non_negative("method.artificial_viscosity.sound_speed", me.av_sound_speed);
  check.magnitude_at_most("method.artificial_viscosity.sound_speed", me.av_sound_speed, kMaxSoundSpeed,
                          kMaxSoundSpeedWhy);
  if (me.method == Method::StressParticleSph && me.density == DensityMode::Continuity)
    check.fail("method.density", "stress_particle_sph supports constant density only (as in every thesis case)");
  check_stabilisation(c, check);
}

}  // namespace spsph::io::detail
