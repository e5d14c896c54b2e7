// summary.json's run facts and the generic metrics of a run's end state.

#include "HostCopy.hpp"
#include "RunOutput.hpp"

#include <spsph/core/BuildInfo.hpp>
#include <spsph/core/SmoothingKernel.hpp>
#include <spsph/io/Names.hpp>
#include <spsph/kernels/StressRoughness.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace spsph::setup {

namespace {

/// RMS deviation of sigma_yy from its linear-MLS smoothing (h = 1.5 dx) on the stress carriers
/// (StressRoughness.hpp): the nodes in Standard SPH, the stress-points in Stress-Particle SPH.
template <int Dim>
double syy_roughness(const PhaseOutput<Dim, MS>& phase, double dx) {
  const auto c = phase.stress_carrier();
  return stress_roughness(Exec(), c.position, c.mass, c.density, c.stress, StressLayout<Dim>::yy,
                          CubicSplineKernel<Dim>(1.5 * dx));
}

template <int Dim>
void add_end_state_metrics(const io::CaseConfig& config, Simulation<Dim, MS>& simulation, io::RunSummary& summary) {
  auto& phase = simulation.phase_output(0);
  phase.refresh_for_output();
  const auto nodes = phase.node_fields();
  const auto u = flatten(nodes.velocity), disp = flatten(nodes.displacement), m = flatten(nodes.mass),
             eps = flatten(nodes.plastic_strain);
  double kinetic = 0, max_disp = 0, max_eps = 0, momentum[3] = {};
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    double d2 = 0, u2 = 0;
    for (int d = 0; d < Dim; ++d) {
      d2 += std::pow(disp[i * Dim + d], 2);
      u2 += std::pow(u[i * Dim + d], 2);
      momentum[d] += m[i] * u[i * Dim + d];
    }
    kinetic += 0.5 * m[i] * u2;
    max_disp = std::max(max_disp, std::sqrt(d2));
    if (!eps.empty()) max_eps = std::max(max_eps, eps[i]);  // water has no plastic strain
  }
  summary.metrics = {{"dt", simulation.dt()},
                     {"kinetic_energy", kinetic},
                     {"max_displacement", max_disp},
                     {"max_plastic_strain", max_eps},
                     {"momentum_x", momentum[0]}};
  if constexpr (Dim >= 2) {
    summary.metrics.push_back({"momentum_y", momentum[1]});
    // After a divergence the particles may be too far apart for a cell grid: no roughness then.
    double roughness = std::numeric_limits<double>::quiet_NaN();
    try {
      roughness = syy_roughness<Dim>(phase, config.dx);
    } catch (const std::domain_error&) {
    }
    summary.metrics.push_back({"syy_roughness", roughness});
  }
}

}  // namespace

template <int Dim>
io::RunSummary run_summary(const io::CaseConfig& config, Simulation<Dim, MS>& simulation, double wall_seconds,
                           long steps_timed) {
  io::RunSummary summary;
  const auto& phase = simulation.phase_output(0);
  const std::size_t nodes = phase.node_fields().size();
  summary.case_name = config.name;
  summary.backend = Exec::name();
  summary.threads = static_cast<int>(Exec().concurrency());
  summary.n_nodes = nodes;
  summary.n_stress_points = phase.stress_point_fields().size();
  summary.steps = simulation.steps();
  summary.final_time = simulation.time();
  summary.wall_seconds = wall_seconds;
  summary.node_steps_per_s =
      wall_seconds > 0 ? static_cast<double>(nodes) * static_cast<double>(steps_timed) / wall_seconds : 0;
  summary.extra_strings = {{"method", io::to_string(config.method.method)},
                           {"material", io::to_string(config.material.model)},
                           {"kernel", config.method.kernel},
                           {"method_details", method_description(config)},
                           {"source", config.source},
                           {"spsph_version", build_info().spsph_version}};
  // Generic metrics; case-specific ones come from the probes (probe.<name>.final/min/max).
  add_end_state_metrics<Dim>(config, simulation, summary);
  long builds = 0;  // every phase's: a run's list-build cost beside its wall time (Verlet skin)
  for (std::size_t p = 0; p < simulation.phase_count(); ++p)
    builds += simulation.phase_output(p).neighbour_list_builds();
  summary.metrics.push_back({"neighbour_list_builds", static_cast<double>(builds)});
  return summary;
}

template io::RunSummary run_summary<1>(const io::CaseConfig&, Simulation<1, MS>&, double, long);
template io::RunSummary run_summary<2>(const io::CaseConfig&, Simulation<2, MS>&, double, long);
template io::RunSummary run_summary<3>(const io::CaseConfig&, Simulation<3, MS>&, double, long);

}  // namespace spsph::setup
