// Case-file section [[probe]]: time series sampled at the particle nearest to a point.

#include "CaseSections.hpp"

#include <spsph/io/Names.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>

namespace spsph::io::detail {

namespace {

/// A CSV column name: [A-Za-z0-9_]+.
bool is_probe_name(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  });
}

void check_probe_field(const ProbeConfig& pr, const std::string& p, int dim, const Checker& check) {
  const ProbeFieldName* f = find_name(kProbeFieldNames, pr.field);
  if (!f) {
    const auto exists = [&](const ProbeFieldName& e) { return e.min_dim <= dim; };
    check.fail(p + ".field",
               "unknown field " + in_quotes(pr.field) + "; expected one of " + name_list(kProbeFieldNames, exists));
  }
  if (f->min_dim > dim)
    check.fail(p + ".field", "field " + in_quotes(pr.field) + " does not exist when dim = " + std::to_string(dim));
}

/// Distance from `point` to the nearest block's nodes (to their bounding box) [m], without
/// overflow for far-away points.
double distance_to_blocks(const CaseConfig& c, const Vec3& point) {
  double best = std::numeric_limits<double>::infinity();
  for (const BlockConfig& b : c.blocks) {
    const double shift = b.placement == Placement::CellCentred ? 0.5 : 0.0;
    double largest_gap = 0, sum = 0;
    for (int d = 0; d < c.dim; ++d) {
      const double lo = b.origin[d] + shift * c.dx, hi = b.origin[d] + (b.count[d] - 1 + shift) * c.dx;
      const double gap = std::max({0.0, lo - point[d], point[d] - hi});
      largest_gap = std::max(largest_gap, gap);
      sum += gap * gap;
    }
    best = std::min(best, largest_gap > 1e150 ? largest_gap : std::sqrt(sum));
  }
  return best;
}

/// A probe samples the particle nearest to its point at t = 0: a point farther than twice the
/// kernel support from every node is a mistake (a wrong unit, a typo), not a measurement.
void check_probe_point(const CaseConfig& c, const ProbeConfig& pr, const std::string& p, const Checker& check) {
  const double h = c.method.h_over_dx * c.dx;
  const double limit = 4 * h + (pr.set == "stress_points" ? c.dx : 0.0);
  const double distance = distance_to_blocks(c, pr.point);
  if (distance > limit)
    check.fail(p + ".point",
               fmt_vec(pr.point, c.dim) + " is " + fmt(distance) + " m from the nearest node, more than " + fmt(limit) +
                   " m (twice the kernel support): a probe samples the particle nearest to its point at " +
                   "t = 0, so the point must lie in the material");
}

}  // namespace

std::vector<ProbeConfig> read_probes(Section& top, int dim) {
  std::vector<ProbeConfig> out;
  const auto tables = top.tables("probe");
  for (std::size_t i = 0; i < tables.size(); ++i) {
    Section s(top.reader(), *tables[i], index_key("probe", i), {"name", "field", "set", "point"});
    ProbeConfig p;
    const auto name = s.string("name");
    if (!name) s.missing("name");
    p.name = *name;
    const auto field = s.string("field");
    if (!field) s.missing("field");
    p.field = *field;
    p.set = s.string("set").value_or("nodes");
    p.point = s.required_vector("point", dim);
    out.push_back(p);
  }
  return out;
}

void check_probes(const CaseConfig& c, const Checker& check) {
  std::set<std::string> probe_names;
  for (std::size_t i = 0; i < c.probes.size(); ++i) {
    const ProbeConfig& pr = c.probes[i];
    const std::string p = index_key("probe", i);
    if (!is_probe_name(pr.name))
      check.fail(p + ".name", "must match [A-Za-z0-9_]+ (a CSV column), got " + in_quotes(pr.name));
    check.unique_name(probe_names, p + ".name", pr.name, "probe");
    check_probe_field(pr, p, c.dim, check);
    if (!find_name(kProbeSetNames, pr.set)) check.fail(p + ".set", expected_one_of(name_list(kProbeSetNames), pr.set));
    if (pr.set == "stress_points" && c.method.method != Method::StressParticleSph)
      check.fail(p + ".set", "stress_points exist only with method.name = stress_particle_sph");
    const ProbeFieldName* field = find_name(kProbeFieldNames, pr.field);
    if (pr.set == "stress_points" && field && field->nodes_only)
      check.fail(p + ".field", "field " + in_quotes(pr.field) + " is a node quantity; use set = \"nodes\"");
    for (int d = 0; d < c.dim; ++d) check.finite(p + ".point", pr.point[d]);
    check_probe_point(c, pr, p, check);
  }
}

}  // namespace spsph::io::detail
