// Case-file sections [time] (end time, step, output interval) and [gravity].

#include "CaseSections.hpp"

#include <cmath>
#include <string>

namespace spsph::io::detail {

namespace {

/// Gravity beyond about 1000 g is a mistyped number: geotechnical centrifuge tests, the strongest
/// body forces soil models meet, run at up to a few hundred g.
constexpr double kMaxGravity = 1e4;
constexpr const char* kMaxGravityWhy = " m/s^2 (about 1000 g; centrifuge tests reach a few hundred g)";

/// time.max_steps: a step count > 0. A case file must give a count; -1 (unlimited) is the value
/// TimeConfig holds when the key is absent, so only a CaseConfig may carry it.
void check_max_steps(long n, bool from_file, const Checker& check) {
  if (n > 0 || (!from_file && n == -1)) return;
  check.fail("time.max_steps",
             (from_file ? "must be > 0, got " : "must be > 0 (or -1: unlimited), got ") + std::to_string(n));
}

}  // namespace

TimeConfig read_time(Section& top) {
  Reader& r = top.reader();
  const toml::table* t = top.table("time");
  if (!t) throw CaseError(r.source(), "time.end_time", 0, "required key is missing" + r.where("time", nullptr).note);
  Section s(r, *t, "time", {"end_time", "dt", "courant", "force_dt", "output_interval", "max_steps"});
  TimeConfig c;
  c.end_time = s.required_number("end_time");
  c.dt = s.number("dt");
  c.courant = s.number("courant", c.courant);
  c.force_dt = s.boolean("force_dt", c.force_dt);
  c.output_interval = s.number("output_interval", c.output_interval);
  if (const auto n = s.integer("max_steps")) {
    check_max_steps(*n, true, r.checker());
    c.max_steps = *n;
  }
  return c;
}

void check_time(const TimeConfig& t, const Checker& check) {
  check.positive("time.end_time", t.end_time);
  if (t.dt) check.positive("time.dt", *t.dt);
  if (!(t.courant > 0 && t.courant <= 1)) check.fail("time.courant", "must be in (0, 1], got " + fmt(t.courant));
  check.non_negative("time.output_interval", t.output_interval);
  check_max_steps(t.max_steps, false, check);
}

GravityConfig read_gravity(Section& top, int dim) {
  GravityConfig g;
  if (const toml::table* t = top.table("gravity")) {
    Section s(top.reader(), *t, "gravity", {"acceleration", "ramp_time"});
    g.acceleration = s.required_vector("acceleration", dim);
    g.ramp_time = s.number("ramp_time", 0.0);
  }
  return g;
}

void check_gravity(const GravityConfig& g, int dim, const Checker& check) {
  double g2 = 0;
  for (int d = 0; d < dim; ++d) {
    check.finite("gravity.acceleration", g.acceleration[d]);
    g2 += g.acceleration[d] * g.acceleration[d];
  }
  check.magnitude_at_most("gravity.acceleration", std::sqrt(g2), kMaxGravity, kMaxGravityWhy);
  check.non_negative("gravity.ramp_time", g.ramp_time);
}

}  // namespace spsph::io::detail
