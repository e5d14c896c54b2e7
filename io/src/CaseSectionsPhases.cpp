// Two-phase cases: [[phase]] tables and the [coupling] section (thesis Chapter 8).
//
// Each [[phase]] is read as a case of its own: the file's shared top-level keys (dim, dx, time,
// gravity, walls, output; probes go to the first phase) with the phase's `block`, `material`,
// `method` and `stress_points` in place of top-level ones, through the same readers and checks as
// a single-phase case, so every key means what it means there and errors point at its line.

#include "CaseSections.hpp"

#include <spsph/io/Names.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <string_view>

namespace spsph::io::detail {

namespace {

constexpr std::string_view kPhaseKeys[] = {"block", "material", "method", "stress_points"};

CouplingConfig read_coupling(Reader& r, const toml::table& root, const std::vector<std::string>& names) {
  const toml::table* t = root["coupling"].as_table();
  if (!t) throw CaseError(r.source(), "coupling", 0, "a two-phase case needs a [coupling] table (soil, water)");
  Section s(r, *t, "coupling",
            {"soil", "water", "solid_fraction", "evolve_solid_fraction", "drag", "terminal_velocity",
             "particle_reynolds", "min_water_fraction", "pore_pressure_cspm", "drag_start_time"});
  CouplingConfig c;
  c.soil = s.string("soil").value_or("");
  c.water = s.string("water").value_or("");
  for (const auto* key : {"soil", "water"}) {
    const std::string& v = std::string_view(key) == "soil" ? c.soil : c.water;
    if (v.empty()) s.missing(key);
    bool found = false;
    for (const auto& n : names) found = found || n == v;
    if (!found)
      s.fail(
          key, "names no [[phase]]: " + in_quotes(v) + " (phases: " + [&] {
            std::string list;
            for (const auto& n : names) list += (list.empty() ? "" : ", ") + in_quotes(n);
            return list;
          }() + ")");
  }
  c.solid_fraction = s.required_number("solid_fraction", " (phi_s of the soil at t = 0)");
  c.evolve_solid_fraction = s.boolean("evolve_solid_fraction", c.evolve_solid_fraction);
  if (const auto d = s.choice("drag", kDragLawNames)) c.drag = *d;
  if (c.drag != DragLawChoice::None) {
    c.terminal_velocity = s.required_number("terminal_velocity", " (U_t of Eq. (8.25), needed by the drag)");
    c.particle_reynolds = s.required_number("particle_reynolds", " (Re_p of Eq. (8.25), needed by the drag)");
  } else {
    s.forbid("terminal_velocity", "is a drag parameter, and coupling.drag is \"none\"");
    s.forbid("particle_reynolds", "is a drag parameter, and coupling.drag is \"none\"");
    s.forbid("drag_start_time", "is a drag parameter, and coupling.drag is \"none\"");
  }
  c.drag_start_time = s.number("drag_start_time", c.drag_start_time);
  c.min_water_fraction = s.number("min_water_fraction", c.min_water_fraction);
  c.pore_pressure_cspm = s.boolean("pore_pressure_cspm", c.pore_pressure_cspm);
  return c;
}

void check_coupling(const CaseConfig& c, const Checker& check) {
  const CouplingConfig& k = c.coupling;
  // phi_s = 0 would leave the soil nodes massless (rho^(s) = phi_s rho_s): a soil phase needs soil.
  if (!(k.solid_fraction > 0 && k.solid_fraction < 1))
    check.fail("coupling.solid_fraction", "must be in (0, 1), got " + fmt(k.solid_fraction));
  if (k.soil == k.water) check.fail("coupling.water", "names the same phase as coupling.soil");
  if (k.drag != DragLawChoice::None) {
    check.positive("coupling.terminal_velocity", k.terminal_velocity);
    check.positive("coupling.particle_reynolds", k.particle_reynolds);
  }
  if (!(k.drag_start_time >= 0 && std::isfinite(k.drag_start_time)))
    check.fail("coupling.drag_start_time", "must be a finite time >= 0 s, got " + fmt(k.drag_start_time));
  if (!(k.min_water_fraction > 0 && k.min_water_fraction < 1))
    check.fail("coupling.min_water_fraction", "must be in (0, 1), got " + fmt(k.min_water_fraction));
}

}  // namespace

CaseConfig parse_phases(const toml::table& root, const std::string& source, const std::vector<Override>& applied,
                        const std::string& default_name,
                        const std::function<CaseConfig(Reader&, const toml::table&)>& convert_and_validate) {
  const toml::array* list = root["phase"].as_array();
  const int list_line = line_of(root["phase"].node()->source());
  if (!list || list->empty() || !list->is_array_of_tables())
    throw CaseError(source, "phase", list_line, "must be an array of tables, [[phase]]");
  for (const auto key : kPhaseKeys)
    if (const toml::node* n = root.get(key))
      throw CaseError(source, std::string(key), line_of(n->source()),
                      "with [[phase]] tables, every phase gives its own " + std::string(key));
  CaseConfig out;
  std::vector<CaseConfig> phases;
  std::vector<std::string> names;
  // [[probe]] tables sample the phase their `phase` key names (default: the first); each phase's
  // sub-case gets its own, checked against its own particles.
  std::vector<std::string> probe_phase;
  const toml::array* probes = root["probe"].as_array();
  if (probes)
    for (std::size_t i = 0; i < probes->size(); ++i) {
      const toml::table* t = probes->get(i)->as_table();
      const toml::node* phase_key = t ? t->get("phase") : nullptr;
      if (phase_key && !phase_key->is_string())
        throw CaseError(source, index_key("probe", i) + ".phase", line_of(phase_key->source()),
                        "expected a phase's name (a string)");
      probe_phase.push_back(phase_key ? phase_key->as_string()->get() : std::string());
    }
  std::vector<std::pair<std::size_t, std::size_t>> probe_home(probe_phase.size());  // (phase, index in it)
  for (std::size_t k = 0; k < list->size(); ++k) {
    const toml::table& phase = *list->get(k)->as_table();
    Reader reader(source, applied);
    const std::string prefix = index_key("phase", k);
    std::vector<std::string_view> allowed = {"name"};
    allowed.insert(allowed.end(), std::begin(kPhaseKeys), std::end(kPhaseKeys));
    Section s(reader, phase, prefix, allowed);
    const auto name = s.string("name");
    if (!name || name->empty()) s.missing("name");
    for (const auto& n : names)
      if (n == *name) s.fail("name", "two phases are named " + in_quotes(*name));
    names.push_back(*name);
    toml::table merged = root;
    merged.erase("phase");
    merged.erase("coupling");
    merged.erase("probe");
    if (probes) {
      toml::array own;
      for (std::size_t i = 0; i < probes->size(); ++i) {
        if (!(probe_phase[i] == *name || (k == 0 && probe_phase[i].empty()))) continue;
        toml::table t = *probes->get(i)->as_table();
        t.erase("phase");
        probe_home[i] = {k, own.size()};
        own.push_back(std::move(t));
      }
      if (!own.empty()) merged.insert("probe", std::move(own));
    }
    for (auto&& [key, node] : phase)
      if (key.str() != "name") merged.insert_or_assign(key, node);
    phases.push_back(convert_and_validate(reader, merged));
  }
  if (phases.size() != 2)
    throw CaseError(
        source, "phase", list_line,
        "a two-phase case has two [[phase]] tables (soil, then water), got " + std::to_string(phases.size()));
  for (std::size_t i = 0; i < probe_phase.size(); ++i)
    if (!probe_phase[i].empty() && std::find(names.begin(), names.end(), probe_phase[i]) == names.end())
      throw CaseError(source, index_key("probe", i) + ".phase",
                      line_of(probes->get(i)->as_table()->get("phase")->source()),
                      "names no [[phase]]: " + in_quotes(probe_phase[i]));
  Reader reader(source, applied);
  out = phases.front();
  out.probes.clear();
  for (std::size_t i = 0; i < probe_phase.size(); ++i) {
    const auto [k, j] = probe_home[i];
    out.probes.push_back(phases[k].probes[j]);
    out.probes.back().phase = names[k];
    for (std::size_t e = 0; e < i; ++e)
      if (out.probes[e].name == out.probes[i].name)
        throw CaseError(source, index_key("probe", i) + ".name", 0,
                        "two probes are named " + in_quotes(out.probes[i].name) + " (CSV columns must differ)");
  }
  out.coupling = read_coupling(reader, root, names);
  out.phases = phases;
  out.phase_names = names;
  const Checker check = reader.checker();
  check_coupling(out, check);
  const auto is_water = [](const CaseConfig& p) { return p.method.method == Method::WeaklyCompressibleSph; };
  if (out.coupling.soil != names[0] || out.coupling.water != names[1])
    check.fail("coupling.soil", "list the soil phase first and the water phase second");
  if (is_water(phases[0])) check.fail("coupling.soil", in_quotes(names[0]) + " is a water (wcsph) phase");
  if (!is_water(phases[1]))
    check.fail("coupling.water", in_quotes(names[1]) + " is not a water phase (method.name = \"wcsph\")");
  if (phases[0].method.h_over_dx != phases[1].method.h_over_dx || phases[0].method.kernel != phases[1].method.kernel)
    check.fail("phase[1].method.h_over_dx", "the soil and water phases must use the same kernel and h_over_dx");
  if (out.dim != 2) check.fail("dim", "two-phase cases are implemented in 2D");
  (void)default_name;
  return out;
}

}  // namespace spsph::io::detail
