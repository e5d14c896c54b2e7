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

/// The water phase (wcsph) and the water material go together; what a water phase does not have.
void check_water_method(const CaseConfig& c, const Checker& check) {
  const MethodConfig& me = c.method;
  const bool wcsph = me.method == Method::WeaklyCompressibleSph;
  const bool water = c.material.model == MaterialModel::Water;
  if (wcsph && !water)
    check.fail("material.model", in_quotes(to_string(c.material.model)) +
                                     " is a soil model; a wcsph (water) phase needs material.model = \"water\"");
  if (water && !wcsph)
    check.fail("method.name", "material.model = \"water\" is simulated by method.name = \"wcsph\", got " +
                                  in_quotes(to_string(me.method)));
  if (me.initial_pressure_given && !wcsph)
    check.fail("method.initial_pressure", "is a water (wcsph) option; soil starts stress-free");
  if (me.density_diffusion != 0 && !wcsph) check.fail("method.density_diffusion", "is a water (wcsph) option");
  check.in_closed("method.density_diffusion", me.density_diffusion, 0.0, 1.0);
  if (!wcsph) return;
  if (me.density != DensityMode::Continuity)
    check.fail("method.density", "a wcsph phase evolves its density by continuity (Eq. (8.38)); remove the key");
  if (me.cspm) check.fail("method.cspm", "is not available for a wcsph (water) phase");
  if (me.damping > 0) check.fail("method.damping", "is not available for a wcsph (water) phase");
  if (me.initial_pressure_given && me.initial_pressure == InitialPressure::Hydrostatic && c.gravity.ramp_time > 0)
    check.fail("method.initial_pressure",
               "\"hydrostatic\" balances the gravity at t = 0, which gravity.ramp_time makes zero; use \"zero\"");
  if (!c.boundaries.empty())
    check.fail("boundary", "node boundary groups are not available for a wcsph phase; use [[wall]]");
  if (c.dim == 1) check.fail("method.name", "wcsph is implemented in 2D and 3D (walls in 2D)");
  for (std::size_t p = 0; p < c.probes.size(); ++p)
    if (c.probes[p].field == "eps_p")
      check.fail(index_key("probe", p) + ".field", "water has no plastic strain; use \"syy\" (-p_w) or \"uy\"");
}

}  // namespace

MethodConfig read_method(Section& top) {
  MethodConfig m;
  const toml::table* t = top.table("method");
  if (!t) return m;
  Section s(
      top.reader(), *t, "method",
      {"name", "kernel", "h_over_dx", "density", "cspm", "update_positions", "xsph_epsilon", "damping",
       "artificial_viscosity", "artificial_stress", "particle_shifting", "initial_pressure", "density_diffusion"});
  if (const auto n = s.choice("name", kMethodNames)) m.method = *n;
  // Water always evolves its density by continuity (8.38): the pressure follows from it.
  if (m.method == Method::WeaklyCompressibleSph) m.density = DensityMode::Continuity;
  if (const auto p = s.choice("initial_pressure", kInitialPressureNames)) {
    m.initial_pressure = *p;
    m.initial_pressure_given = true;
  }
  m.density_diffusion = s.number("density_diffusion", m.density_diffusion);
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
  check_stabilisation(c, check);
  check_water_method(c, check);
}

}  // namespace spsph::io::detail
