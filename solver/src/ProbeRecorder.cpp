// probes.csv: the particle of each probe's set nearest to its point at t = 0, sampled every step,
// with the per-probe statistics of summary.json.

#include "RunOutput.hpp"

#include <spsph/core/Math.hpp>
#include <spsph/core/StressLayout.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>
#include <stdexcept>

namespace spsph::setup {

namespace {

/// Probe field codes gathered on the device each step.
enum ProbeCode : int {
  ProbeVelocity = 0,
  ProbeStress = 8,
  ProbePlasticStrain = 16,
  ProbePosition = 20,
  ProbeDisplacement = 24,
  ProbeDisplacementMagnitude = 28
};

template <int Dim>
int probe_code(const std::string& field) {
  using L = StressLayout<Dim>;
  auto axis_of = [](char c) { return c - 'x'; };
  if (field.size() == 2 && field[0] == 'u') return ProbeVelocity + axis_of(field[1]);
  if (field == "x" || field == "y" || field == "z") return ProbePosition + axis_of(field[0]);
  if (field == "eps_p") return ProbePlasticStrain;
  if (field == "disp") return ProbeDisplacementMagnitude;
  if (field.size() == 6 && field.rfind("disp_", 0) == 0) return ProbeDisplacement + axis_of(field[5]);
  if (field == "sxx") return ProbeStress + L::xx;
  if (field == "syy") return ProbeStress + L::yy;
  if (field == "szz") return ProbeStress + L::zz;
  if constexpr (Dim >= 2)
    if (field == "sxy") return ProbeStress + L::xy;
  return -1;
}

template <int Dim, class StressView, class PlasticView>
void gather_probes(const IndexField<MS>& particle, const IndexField<MS>& code, const VectorField<Dim, MS>& velocity,
                   const VectorField<Dim, MS>& position, const VectorField<Dim, MS>& displacement,
                   const StressView& stress, const PlasticView& plastic, const Kokkos::View<double*, MS>& out) {
  Kokkos::parallel_for(
      "spsph::gather_probes", Kokkos::RangePolicy<Exec>(0, particle.extent(0)), KOKKOS_LAMBDA(const int p) {
        const int i = particle(p), c = code(p);
        double v = 0;
        if (c >= ProbeDisplacementMagnitude) {
          for (int d = 0; d < Dim; ++d) v += displacement(i, d) * displacement(i, d);
          v = math::sqrt(v);
        } else if (c >= ProbeDisplacement)
          v = displacement(i, c - ProbeDisplacement);
        else if (c >= ProbePosition)
          v = position(i, c - ProbePosition);
        else if (c >= ProbePlasticStrain)
          v = plastic(i);
        else if (c >= ProbeStress)
          v = stress(i, c - ProbeStress);
        else
          v = velocity(i, c - ProbeVelocity);
        out(p) = v;
      });
}

template <int Dim, class HostPositions>
std::pair<int, double> nearest_particle(const HostPositions& x, const io::Vec3& point) {
  int best = -1;
  double best_r2 = std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < x.extent(0); ++i) {
    double r2 = 0;
    for (int d = 0; d < Dim; ++d) r2 += std::pow(x(i, d) - point[d], 2);
    if (r2 < best_r2) best_r2 = r2, best = static_cast<int>(i);
  }
  return {best, std::sqrt(best_r2)};
}

IndexField<MS> to_device(const std::vector<int>& v, const char* label) {
  IndexField<MS> d(std::string(label), v.size());
  const auto h = Kokkos::create_mirror_view(d);
  for (std::size_t i = 0; i < v.size(); ++i) h(i) = v[i];
  Kokkos::deep_copy(d, h);
  return d;
}

std::vector<std::string> probe_names(const io::CaseConfig& config) {
  std::vector<std::string> names;
  for (const auto& probe : config.probes) names.push_back(probe.name);
  return names;
}

}  // namespace

template <int Dim>
ProbeRecorder<Dim>::ProbeRecorder(const io::CaseConfig& config, Simulation<Dim, MS>& simulation, std::ostream* log)
    : names_(probe_names(config)) {
  // Probes are gathered per phase and set (nodes, stress-points), then merged in case-file order.
  for (std::size_t p = 0; p < config.probes.size(); ++p) {
    const auto& probe = config.probes[p];
    std::size_t phase_index = 0;
    for (std::size_t k = 0; k < config.phase_names.size(); ++k)
      if (config.phase_names[k] == probe.phase) phase_index = k;
    const auto& phase = simulation.phase_output(phase_index);
    const bool has_points = phase.stress_point_fields().size() > 0;
    const bool on_points = probe.set == "stress_points";
    // The case reader has checked the field against the dimension, the set and the phase.
    const int code = probe_code<Dim>(probe.field);
    if (code < 0 || (on_points && code >= ProbeDisplacement))
      throw std::logic_error("probe '" + probe.name + "': field '" + probe.field + "' passed the case checks");
    const auto x = Kokkos::create_mirror_view_and_copy(
        Kokkos::HostSpace(), on_points ? phase.stress_point_fields().position : phase.node_fields().position);
    const auto [best, distance] = nearest_particle<Dim>(x, probe.point);
    if (best < 0) throw CaseSetupError("probe '" + probe.name + "': the " + probe.set + " set is empty");
    auto group = std::find_if(groups_.begin(), groups_.end(),
                              [&](const Group& g) { return g.phase == phase_index && g.on_points == on_points; });
    if (group == groups_.end()) {
      groups_.push_back({});
      group = groups_.end() - 1;
      group->phase = phase_index, group->on_points = on_points;
    }
    group->slot.push_back(p);
    group->host_particle.push_back(best);
    group->host_code.push_back(code);
    // Node stresses that exist only as output: interpolated from the stress-points (Stress-Particle
    // SPH) or -p_w I from the water's pressure (wcsph). Refreshed before each sample.
    const auto& method = config.phases.empty() ? config.method : config.phases[phase_index].method;
    const bool derived_stress = has_points || method.method == io::Method::WeaklyCompressibleSph;
    if (!on_points && derived_stress && code >= ProbeStress && code < ProbePosition) group->needs_interpolation = true;
    if (log)
      *log << "probe " << probe.name << ": " << probe.field << " at "
           << (config.phase_names.empty() ? "" : config.phase_names[phase_index] + " ")
           << (on_points ? "stress-point " : "node ") << best << " (" << distance << " m from the requested point)\n";
  }
  for (auto& g : groups_) {
    g.particle = to_device(g.host_particle, "probes.particle");
    g.code = to_device(g.host_code, "probes.code");
    g.values = Kokkos::View<double*, MS>("probes.values", g.slot.size());
  }
  const std::size_t np = names_.size();
  row_.assign(np, 0.0);
  min_.assign(np, std::numeric_limits<double>::infinity());
  max_.assign(np, -std::numeric_limits<double>::infinity());
  last_.assign(np, 0.0);
  first_nonzero_.assign(np, std::numeric_limits<double>::quiet_NaN());
}

template <int Dim>
void ProbeRecorder<Dim>::open(const std::filesystem::path& directory,
                              const std::optional<std::filesystem::path>& continued) {
  if (continued)
    writer_.emplace(directory / "probes.csv", names_, *continued / "probes.csv", rows_);
  else
    writer_.emplace(directory / "probes.csv", names_);
}

template <int Dim>
void ProbeRecorder<Dim>::archive_state(io::StateArchive& archive) {
  if (writer_) rows_ = writer_->rows();
  io::archive_value(archive, "probes/rows", rows_);
  io::archive_series(archive, "probes/min", min_);
  io::archive_series(archive, "probes/max", max_);
  io::archive_series(archive, "probes/last", last_);
  io::archive_series(archive, "probes/first_nonzero_time", first_nonzero_);
  if (archive.restoring() && min_.size() != names_.size())
    throw io::CheckpointMismatch("the checkpoint has " + std::to_string(min_.size()) + " probes, this case " +
                                 std::to_string(names_.size()));
}

template <int Dim>
void ProbeRecorder<Dim>::record(Simulation<Dim, MS>& simulation) {
  if (names_.empty()) return;
  for (const Group& g : groups_) {
    auto& phase = simulation.phase_output(g.phase);
    if (g.needs_interpolation) phase.refresh_for_output();
    const auto f = g.on_points ? phase.stress_point_fields() : phase.node_fields();
    // Stress-points have no displacement (their probes refuse it): their positions stand in.
    const auto& displacement = f.displacement.extent(0) > 0 ? f.displacement : f.position;
    gather_probes<Dim>(g.particle, g.code, f.velocity, f.position, displacement, f.stress, f.plastic_strain, g.values);
    const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), g.values);
    for (std::size_t k = 0; k < g.slot.size(); ++k) row_[g.slot[k]] = h(k);
  }
  const double time = simulation.time();
  writer_->write(time, row_);
  for (std::size_t p = 0; p < row_.size(); ++p) {
    min_[p] = std::min(min_[p], row_[p]);
    max_[p] = std::max(max_[p], row_[p]);
    last_[p] = row_[p];
    if (std::isnan(first_nonzero_[p]) && row_[p] != 0) first_nonzero_[p] = time;
  }
}

template <int Dim>
void ProbeRecorder<Dim>::add_to(io::RunSummary& summary, const io::CaseConfig& config) const {
  for (std::size_t p = 0; p < names_.size(); ++p) {
    const std::string key = "probe." + names_[p] + ".";
    summary.metrics.push_back({key + "final", last_[p]});
    summary.metrics.push_back({key + "min", min_[p]});
    summary.metrics.push_back({key + "max", max_[p]});
    summary.metrics.push_back({key + "first_nonzero_time", first_nonzero_[p]});
    // With a time-reduced strength (Eq. (5.1)), the strength when plastic flow reached an eps_p
    // probe: Y_failure of the factor of stability FoS = Y_failure / (sqrt(3) rho g H), Eq. (5.2).
    const auto& mat = config.material;
    if (config.probes[p].field == "eps_p" && mat.model == io::MaterialModel::PerzynaVonMises &&
        mat.strength_reduction_rate > 0 && !std::isnan(first_nonzero_[p]))
      summary.metrics.push_back(
          {key + "strength_at_first_yield", (1 - mat.strength_reduction_rate * first_nonzero_[p]) * mat.yield_stress});
  }
}

template class ProbeRecorder<1>;
template class ProbeRecorder<2>;
template class ProbeRecorder<3>;

}  // namespace spsph::setup
