// Case-file section [[wall]]: rigid no-slip (or free-slip) walls of dummy nodes (Section 4.4).

#include "CaseSections.hpp"

#include <cmath>
#include <string>

namespace spsph::io::detail {

std::vector<WallConfig> read_walls(Section& top, int dim) {
  std::vector<WallConfig> out;
  const auto tables = top.tables("wall");
  for (std::size_t i = 0; i < tables.size(); ++i) {
    Section s(
        top.reader(), *tables[i], index_key("wall", i),
        {"name", "points", "layers", "beta_max", "repulsive_force", "repulsive_sound_speed", "slip", "remove_at"});
    WallConfig w;
    w.name = s.string("name").value_or("wall" + std::to_string(i));
    if (dim != 2) s.fail("points", "dummy-node walls are implemented in 2D only (dim = " + std::to_string(dim) + ")");
    const auto pts = s.points("points", 2, 2);
    if (!pts) s.missing("points", " (a polyline [[x0, y0], [x1, y1], ...], material on its left)");
    for (const auto& p : *pts) w.points.push_back({p[0], p[1]});
    if (const auto l = s.integer("layers")) {
      // Checked here, before the narrowing to int.
      if (*l < 1 || *l > 10) s.fail("layers", "must be in [1, 10], got " + std::to_string(*l));
      w.layers = static_cast<int>(*l);
    }
    w.beta_max = s.number("beta_max", w.beta_max);
    w.repulsive_force = s.boolean("repulsive_force", w.repulsive_force);
    w.repulsive_sound_speed = s.number("repulsive_sound_speed", w.repulsive_sound_speed);
    if (const auto slip = s.string("slip")) {
      if (*slip != "no_slip" && *slip != "free_slip")
        s.fail("slip", "expected one of no_slip, free_slip; got " + in_quotes(*slip));
      w.free_slip = *slip == "free_slip";
    }
    if (const auto t = s.number("remove_at")) {
      if (!(*t > 0) || !std::isfinite(*t)) s.fail("remove_at", "must be a time > 0 [s], got " + fmt(*t));
      if (w.repulsive_force) s.fail("remove_at", "a removable wall cannot have the repulsive force");
      w.remove_at = *t;
    }
    out.push_back(w);
  }
  return out;
}

void check_walls(const CaseConfig& c, const Checker& check) {
  const MethodConfig& me = c.method;
  for (std::size_t i = 0; i < c.walls.size(); ++i) {
    const WallConfig& w = c.walls[i];
    const std::string p = index_key("wall", i);
    for (std::size_t k = 0; k + 1 < w.points.size(); ++k)
      if (w.points[k] == w.points[k + 1])
        check.fail(p + ".points", "points " + std::to_string(k) + " and " + std::to_string(k + 1) + " coincide");
    if (!(w.beta_max >= 1 && w.beta_max <= 10))
      check.fail(p + ".beta_max", "must be in [1, 10] (the literature uses 1.5-2), got " + fmt(w.beta_max));
    check.non_negative(p + ".repulsive_sound_speed", w.repulsive_sound_speed);
    check.magnitude_at_most(p + ".repulsive_sound_speed", w.repulsive_sound_speed, 1e5,
                            " m/s (sound is at most 2e4 m/s in any solid)");
    if (w.beta_max != c.walls.front().beta_max) check.fail(p + ".beta_max", "all walls must use the same beta_max");
    if (me.cspm)
      check.fail(p, "dummy-node walls are not combined with method.cspm (CSPM is for node boundary conditions)");
    if (w.layers * c.dx < 2 * me.h_over_dx * c.dx * (1 - 1e-9))
      check.fail(p + ".layers", std::to_string(w.layers) + " layers of dx do not cover the kernel support 2h = " +
                                    fmt(2 * me.h_over_dx * c.dx) + " m; use at least " +
                                    std::to_string(static_cast<int>(std::ceil(2 * me.h_over_dx - 1e-9))));
  }
}

}  // namespace spsph::io::detail
