// Case-file section [stress_points]: the stress-points of Stress-Particle SPH (Section 4.8): their
// layout, the node <-> stress-point transfer, and how they move (Section 6.0).

#include "CaseSections.hpp"

#include <spsph/io/Names.hpp>

#include <climits>
#include <cmath>
#include <string>

namespace spsph::io::detail {

namespace {

StressPointConfig read_stress_point_table(Section& top, int dim) {
  StressPointConfig sp;
  if (dim == 1) {  // Dyka's bar: two stress-points per node, on either side (Section 5.2)
    sp.approach = StressPointApproach::Outside;
    sp.configuration = "IIB";
  }
  const toml::table* t = top.table("stress_points");
  if (!t) return sp;
  sp.given = true;
  Section s(top.reader(), *t, "stress_points",
            {"approach", "configuration", "offset", "interpolation", "cspm", "motion", "concentration_threshold",
             "motion_filter_distance", "motion_filter_steps", "boundary_adaptation", "adaptation_speed",
             "isolated_adaptation", "xsph"});
  if (const auto a = s.choice("approach", kStressPointApproachNames)) {
    sp.approach = *a;
    if (!s.has("configuration")) sp.configuration = *a == StressPointApproach::Inside ? "SP2" : "IIB";
  }
  sp.configuration = s.string("configuration").value_or(sp.configuration);
  sp.offset = s.number("offset", sp.offset);
  if (const auto m = s.choice("interpolation", kStressPointTransferNames)) sp.transfer = *m;
  if (const auto c = s.choice("cspm", kStressPointCspmNames)) sp.cspm = *c;
  if (const auto mo = s.choice("motion", kStressPointMotionNames)) {
    sp.motion = *mo;
    sp.motion_given = true;
  }
  sp.concentration_threshold = s.number("concentration_threshold", sp.concentration_threshold);
  sp.motion_filter_distance = s.number("motion_filter_distance", sp.motion_filter_distance);
  if (const auto n = s.integer("motion_filter_steps")) sp.motion_filter_steps = *n;
  sp.boundary_adaptation = s.boolean("boundary_adaptation", sp.boundary_adaptation);
  sp.adaptation_speed = s.number("adaptation_speed", sp.adaptation_speed);
  sp.isolated_adaptation = s.boolean("isolated_adaptation", sp.isolated_adaptation);
  sp.xsph_given = s.has("xsph");
  sp.xsph = s.boolean("xsph", sp.xsph);
  return sp;
}

/// The configuration exists for the approach and the dimension; returns its table entry.
const StressPointLayoutName& check_layout(const CaseConfig& c, const Checker& check) {
  const StressPointConfig& sp = c.stress_points;
  const bool inside = sp.approach == StressPointApproach::Inside;
  const StressPointLayoutName* layout = find_name(kStressPointLayoutNames, sp.configuration);
  if (!layout || layout->approach != sp.approach) {
    const auto of_approach = [&](const StressPointLayoutName& e) { return e.approach == sp.approach; };
    check.fail("stress_points.configuration", "expected one of " + name_list(kStressPointLayoutNames, of_approach) +
                                                  " for the " + to_string(sp.approach) + " approach; got " +
                                                  in_quotes(sp.configuration));
  }
  if (inside && c.dim == 1)
    check.fail("stress_points.approach", "the inside approach is defined in 2D only; 1D bars use \"outside\"");
  if (!inside && c.dim == 1 && sp.configuration == "IIIA")
    check.fail("stress_points.configuration", "IIIA (three stress-points per node) is defined in 2D only");
  if (c.dim == 3)
    check.fail("stress_points", "stress-point layouts are defined in 1D and 2D only (the thesis has no 3D)");
  if (!(sp.offset > 0 && sp.offset <= 0.5))
    check.fail("stress_points.offset",
               "must satisfy 0 < offset <= 0.5 (r = offset dx, Eq. (4.138)); got " + fmt(sp.offset));
  return *layout;
}

/// The motion rule fits method.update_positions, the approach and the layout; its parameters are
/// in range.
void check_motion(const CaseConfig& c, const StressPointLayoutName& layout, const Checker& check) {
  const StressPointConfig& sp = c.stress_points;
  const MethodConfig& me = c.method;
  const bool inside = sp.approach == StressPointApproach::Inside;
  if (me.update_positions && sp.motion == StressPointMotionRule::Fixed)
    check.fail("stress_points.motion",
               "\"fixed\" contradicts method.update_positions = true; use \"follow_node\" or "
               "\"interpolated_velocity\"");
  if (!me.update_positions && sp.motion != StressPointMotionRule::Fixed)
    check.fail("stress_points.motion", "stress-points move only with method.update_positions = true");
  const bool owned_motion = sp.motion == StressPointMotionRule::FollowNode ||
                            sp.motion == StressPointMotionRule::ConcentrationCriterion ||
                            sp.motion == StressPointMotionRule::VelocityVector;
  if (inside && owned_motion)
    check.fail("stress_points.motion", "\"" + std::string(to_string(sp.motion)) +
                                           "\" needs the outside approach (inside stress-points have no owner node)");
  if (sp.motion == StressPointMotionRule::VelocityVector && (c.dim != 2 || layout.per_node != 2))
    check.fail("stress_points.motion",
               "velocity_vector needs 2D and two stress-points per node (IIA, IIB, IIC or IID)");
  const bool interpolated_motion = sp.motion == StressPointMotionRule::InterpolatedVelocity ||
                                   sp.motion == StressPointMotionRule::ConcentrationCriterion;
  if (sp.xsph_given && sp.xsph && !(interpolated_motion && me.xsph_epsilon > 0))
    check.fail("stress_points.xsph",
               "moves the stress-points with the nodes' XSPH velocity, interpolated; it needs method.xsph_epsilon > 0 "
               "and motion = \"interpolated_velocity\" or \"concentration_criterion\" (the other motions place the "
               "stress-points from their owner node)");
  if (!(sp.concentration_threshold > 0 && sp.concentration_threshold <= 1))
    check.fail("stress_points.concentration_threshold", "must be in (0, 1]; got " + fmt(sp.concentration_threshold));
  if (!(sp.motion_filter_distance >= 0) || !std::isfinite(sp.motion_filter_distance))
    check.fail("stress_points.motion_filter_distance",
               "must be >= 0 (in units of dx); got " + fmt(sp.motion_filter_distance));
  if (sp.motion_filter_steps < 1 || sp.motion_filter_steps > INT_MAX)  // the phase counts steps in an int
    check.fail("stress_points.motion_filter_steps",
               "must be in [1, " + std::to_string(INT_MAX) + "]; got " + std::to_string(sp.motion_filter_steps));
  if (!(sp.adaptation_speed >= 0) || !std::isfinite(sp.adaptation_speed))
    check.fail("stress_points.adaptation_speed", "must be >= 0 [m/s]; got " + fmt(sp.adaptation_speed));
}

}  // namespace

StressPointConfig read_stress_points(Section& top, int dim, const MethodConfig& method) {
  StressPointConfig sp = read_stress_point_table(top, dim);
  if (!sp.motion_given && method.update_positions)
    sp.motion = sp.approach == StressPointApproach::Outside ? StressPointMotionRule::FollowNode
                                                            : StressPointMotionRule::InterpolatedVelocity;
  return sp;
}

void check_stress_points(const CaseConfig& c, const Checker& check) {
  const StressPointConfig& sp = c.stress_points;
  if (c.method.method != Method::StressParticleSph) {
    if (sp.given) check.fail("stress_points", "only used with method.name = \"stress_particle_sph\"");
    return;
  }
  const StressPointLayoutName& layout = check_layout(c, check);
  check_motion(c, layout, check);
  if (sp.approach == StressPointApproach::Inside && sp.transfer == StressPointTransfer::OwnerAverage)
    check.fail("stress_points.interpolation",
               "owner_average needs the outside approach (inside stress-points have no owner)");
}

}  // namespace spsph::io::detail
