#include <spsph/core/BuildInfo.hpp>
#include <spsph/core/FlowMetrics.hpp>
#include <spsph/core/Lattice.hpp>
#include <spsph/core/SmoothingKernel.hpp>
#include <spsph/core/StressPointLayout.hpp>
#include <spsph/core/WallGeometry.hpp>
#include <spsph/core/materials/DruckerPrager.hpp>
#include <spsph/core/materials/LinearElastic.hpp>
#include <spsph/core/materials/PerzynaVonMises.hpp>
#include <spsph/io/FrameWriter.hpp>
#include <spsph/io/Names.hpp>
#include <spsph/io/ProbeWriter.hpp>
#include <spsph/kernels/StressRoughness.hpp>
#include <spsph/solver/RunCase.hpp>
#include <spsph/solver/StandardSphSolver.hpp>
#include <spsph/solver/StressParticleSolver.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace spsph {

namespace {

using Exec = DefaultExecSpace;
using MS = Exec::memory_space;
using Clock = std::chrono::steady_clock;

// ---- selection of nodes -----------------------------------------------------------------------

std::uint32_t face_bits(const std::vector<std::string>& faces) {
  std::uint32_t bits = 0;
  for (const auto& f : faces) {
    const int axis = f[0] - 'x';
    bits |= f[1] == '-' ? node_flags::face_min(axis) : node_flags::face_max(axis);
  }
  return bits;
}

/// A node is selected when it lies on any listed face or inside the box (docs/case-format.md).
template <int Dim>
bool is_selected(const io::Selector& select, std::uint32_t flags, const Real* x, Real tolerance) {
  if (!select.faces.empty() && (flags & face_bits(select.faces)) != 0) return true;
  if (!select.has_box) return false;
  for (int d = 0; d < Dim; ++d)
    if (x[d] < select.box_min[d] - tolerance || x[d] > select.box_max[d] + tolerance) return false;
  return true;
}

// ---- set-up -------------------------------------------------------------------------------------

template <int Dim>
NodeSet<Dim, Kokkos::HostSpace> build_nodes(const io::CaseConfig& config) {
  std::vector<LatticeBlock<Dim>> blocks;
  std::size_t total = 0;
  for (std::size_t b = 0; b < config.blocks.size(); ++b) {
    const auto& bc = config.blocks[b];
    LatticeBlock<Dim> block;
    for (int d = 0; d < Dim; ++d) {
      block.origin[d] = bc.origin[d];
      block.count[d] = bc.count[d];
    }
    block.spacing = config.dx;
    block.density = config.material.density;
    block.placement =
        bc.placement == io::Placement::CellCentred ? LatticePlacement::CellCentred : LatticePlacement::NodeCentred;
    block.face_volume_fractions = bc.face_volume_fractions;
    block.group = static_cast<int>(b);
    blocks.push_back(block);
    total += block.size();
  }
  NodeSet<Dim, Kokkos::HostSpace> nodes(total);
  std::size_t offset = 0;
  for (const auto& block : blocks) {
    fill_lattice_block(nodes, offset, block);
    offset += block.size();
  }
  const Real tolerance = 1e-9 * config.dx;
  for (const auto& iv : config.initial_velocity)
    for (std::size_t i = 0; i < total; ++i) {
      Real x[3] = {};
      for (int d = 0; d < Dim; ++d) x[d] = nodes.position(i, d);
      if (is_selected<Dim>(iv.select, nodes.flags(i), x, tolerance))
        for (int d = 0; d < Dim; ++d) nodes.velocity(i, d) = iv.velocity[d];
    }
  return nodes;
}

template <int Dim>
NodeConstraints<Dim, MS> build_constraints(const io::CaseConfig& config, const NodeSet<Dim, Kokkos::HostSpace>& nodes,
                                           std::vector<std::size_t>& group_sizes) {
  const std::size_t n = nodes.size();
  NodeConstraints<Dim, Kokkos::HostSpace> host(n);
  const Real tolerance = 1e-9 * config.dx;
  for (const auto& group : config.boundaries) {
    std::size_t count = 0;
    for (std::size_t i = 0; i < n; ++i) {
      Real x[3] = {};
      for (int d = 0; d < Dim; ++d) x[d] = nodes.position(i, d);
      if (!is_selected<Dim>(group.select, nodes.flags(i), x, tolerance)) continue;
      ++count;
      for (const auto& [axis, value] : group.fixed_velocity) {
        host.fixed_velocity_mask(i) |= 1u << axis;
        host.fixed_velocity(i, axis) = value;
      }
      // Zero traction t_c = sigma_nc n_n on each listed face of this node (normal axis n).
      for (const auto& face : group.select.faces) {
        const int normal = face[0] - 'x';
        const std::uint32_t bit = face[1] == '-' ? node_flags::face_min(normal) : node_flags::face_max(normal);
        if ((nodes.flags(i) & bit) == 0) continue;
        for (const int c : group.zero_traction) host.zero_stress_mask(i) |= 1u << stress_component<Dim>(normal, c);
      }
      if (group.symmetry_axis >= 0) {
        const int a = group.symmetry_axis;
        host.fixed_velocity_mask(i) |= 1u << a;
        host.fixed_velocity(i, a) = 0;
        for (int t = 0; t < Dim; ++t)
          if (t != a) host.zero_stress_mask(i) |= 1u << stress_component<Dim>(a, t);
      }
    }
    group_sizes.push_back(count);
    if (count == 0) throw CaseSetupError("boundary '" + group.name + "': its selector matches no node");
  }
  NodeConstraints<Dim, MS> constraints(n);
  Kokkos::deep_copy(constraints.fixed_velocity_mask, host.fixed_velocity_mask);
  Kokkos::deep_copy(constraints.fixed_velocity, host.fixed_velocity);
  Kokkos::deep_copy(constraints.zero_stress_mask, host.zero_stress_mask);
  constraints.any = !config.boundaries.empty();
  return constraints;
}

LinearElastic make_elastic(const io::MaterialConfig& m) {
  LinearElastic e;
  e.young_modulus = m.young_modulus;
  e.poisson_ratio = m.poisson_ratio;
  return e;
}

/// The signal speed of the Courant condition: the material's sqrt(E / rho), or the AV's c when
/// that is larger (Bui et al. 2008 and the thesis take c = 600 m/s for the soil cases).
double sound_speed(const io::CaseConfig& config) {
  return std::max(make_elastic(config.material).sound_speed(config.material.density), config.method.av_sound_speed);
}

double smoothing_length(const io::CaseConfig& config) { return config.method.h_over_dx * config.dx; }

// ---- probes -------------------------------------------------------------------------------------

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

// ---- frames -------------------------------------------------------------------------------------

template <class View>
std::vector<double> flatten(const View& v) {
  const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
  const std::size_t n = h.extent(0);
  const std::size_t nc = static_cast<int>(View::rank) == 1 ? 1 : h.extent(1);
  std::vector<double> out(n * nc);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t c = 0; c < nc; ++c) {
      if constexpr (static_cast<int>(View::rank) == 1)
        out[i] = h(i);
      else
        out[i * nc + c] = h(i, c);
    }
  return out;
}

// ---- the two solvers, as the driver sees them ------------------------------------------------
// Stress and plastic strain live on the nodes in Standard SPH; in Stress-Particle SPH on the
// stress-points, and the nodes carry the values interpolated from them (refreshed for output).

template <int Dim, class M, class K>
const auto& node_stress_of(const StandardSphSolver<Dim, M, K, Exec>& s) {
  return s.stress();
}
template <int Dim, class M, class K>
auto node_plastic_strain_of(const StandardSphSolver<Dim, M, K, Exec>& s) {
  return s.plastic_strain();
}
template <int Dim, class M, class K>
void refresh_for_output(StandardSphSolver<Dim, M, K, Exec>&) {}
template <int Dim, class M, class K>
std::size_t stress_point_count(const StandardSphSolver<Dim, M, K, Exec>&) {
  return 0;
}

template <int Dim, class M, class K>
const auto& node_stress_of(const StressParticleSolver<Dim, M, K, Exec>& s) {
  return s.node_stress();
}
template <int Dim, class M, class K>
auto node_plastic_strain_of(const StressParticleSolver<Dim, M, K, Exec>& s) {
  return Kokkos::subview(s.node_plastic_strain(), Kokkos::ALL, 0);
}
template <int Dim, class M, class K>
void refresh_for_output(StressParticleSolver<Dim, M, K, Exec>& s) {
  s.refresh_interpolated_fields();
}
template <int Dim, class M, class K>
std::size_t stress_point_count(const StressParticleSolver<Dim, M, K, Exec>& s) {
  return s.stress_points().size();
}

/// sigma_yy roughness (StressRoughness.hpp) on the particles that carry the stress: the nodes in
/// Standard SPH, the stress-points in Stress-Particle SPH.
template <int Dim, class M, class K>
double syy_roughness(const StandardSphSolver<Dim, M, K, Exec>& s, double dx) {
  const auto& n = s.nodes();
  return stress_roughness(Exec(), n.position, n.mass, n.density, s.stress(), StressLayout<Dim>::yy,
                          CubicSplineKernel<Dim>(1.5 * dx));
}
template <int Dim, class M, class K>
double syy_roughness(const StressParticleSolver<Dim, M, K, Exec>& s, double dx) {
  const auto& p = s.stress_points();
  return stress_roughness(Exec(), p.position, p.mass, p.density, p.stress, StressLayout<Dim>::yy,
                          CubicSplineKernel<Dim>(1.5 * dx));
}

template <int Dim, class Solver>
io::ParticleFrame node_frame(const Solver& solver) {
  const auto& nodes = solver.nodes();
  io::ParticleFrame frame;
  frame.set = "nodes";
  frame.dim = Dim;
  frame.count = nodes.size();
  frame.fields.push_back({"position", Dim, flatten(nodes.position), io::FieldKind::Vector});
  frame.fields.push_back({"velocity", Dim, flatten(nodes.velocity), io::FieldKind::Vector});
  frame.fields.push_back({"displacement", Dim, flatten(solver.displacement()), io::FieldKind::Vector});
  frame.fields.push_back(
      {"stress", StressLayout<Dim>::count, flatten(node_stress_of(solver)), io::FieldKind::Components});
  frame.fields.push_back({"plastic_strain", 1, flatten(node_plastic_strain_of(solver)), io::FieldKind::Auto});
  frame.fields.push_back({"density", 1, flatten(nodes.density), io::FieldKind::Auto});
  return frame;
}

/// The dummy nodes behind the walls (fixed; written with every frame so each frame is complete).
template <int Dim, class Solver>
void append_dummy_frame(const Solver& solver, std::vector<io::ParticleFrame>& frames) {
  if (!solver.walls().active()) return;
  const auto& dummies = solver.walls().dummies();
  io::ParticleFrame frame;
  frame.set = "dummy_nodes";
  frame.dim = Dim;
  frame.count = dummies.size();
  frame.fields.push_back({"position", Dim, flatten(dummies.position), io::FieldKind::Vector});
  frame.fields.push_back({"wall_distance", 1, flatten(dummies.wall_distance), io::FieldKind::Auto});
  frames.push_back(std::move(frame));
}

template <int Dim, class M, class K>
std::vector<io::ParticleFrame> frames_of(const StandardSphSolver<Dim, M, K, Exec>& solver) {
  std::vector<io::ParticleFrame> frames{node_frame<Dim>(solver)};
  append_dummy_frame<Dim>(solver, frames);
  return frames;
}

template <int Dim, class M, class K>
std::vector<io::ParticleFrame> frames_of(const StressParticleSolver<Dim, M, K, Exec>& solver) {
  const auto& points = solver.stress_points();
  io::ParticleFrame sp;
  sp.set = "stress_points";
  sp.dim = Dim;
  sp.count = points.size();
  sp.fields.push_back({"position", Dim, flatten(points.position), io::FieldKind::Vector});
  sp.fields.push_back({"velocity", Dim, flatten(points.velocity), io::FieldKind::Vector});
  sp.fields.push_back({"stress", StressLayout<Dim>::count, flatten(points.stress), io::FieldKind::Components});
  sp.fields.push_back({"plastic_strain", 1, flatten(points.plastic_strain), io::FieldKind::Auto});
  std::vector<io::ParticleFrame> frames{node_frame<Dim>(solver), sp};
  append_dummy_frame<Dim>(solver, frames);
  return frames;
}

/// Probes of the stress-point set (Stress-Particle SPH only): velocity (as interpolated), stress,
/// plastic strain and position of the stress-point nearest to the probe point.
template <int Dim, class M, class K>
void gather_stress_point_probes(const StressParticleSolver<Dim, M, K, Exec>& solver, const IndexField<MS>& particle,
                                const IndexField<MS>& code, const Kokkos::View<double*, MS>& out) {
  const auto& p = solver.stress_points();
  gather_probes<Dim>(particle, code, p.velocity, p.position, p.position, p.stress, p.plastic_strain, out);
}
template <int Dim, class M, class K>
void gather_stress_point_probes(const StandardSphSolver<Dim, M, K, Exec>&, const IndexField<MS>&, const IndexField<MS>&,
                                const Kokkos::View<double*, MS>&) {}

template <int Dim, class M, class K>
VectorField<Dim, MS> stress_point_positions(const StressParticleSolver<Dim, M, K, Exec>& solver) {
  return solver.stress_points().position;
}
template <int Dim, class M, class K>
VectorField<Dim, MS> stress_point_positions(const StandardSphSolver<Dim, M, K, Exec>&) {
  return {};
}

// ---- flow metrics (2D runs with moving nodes) ----------------------------------------------------

template <int Dim>
double total_kinetic_energy(const VectorField<Dim, MS>& velocity, const ScalarField<MS>& mass) {
  double sum = 0;
  Kokkos::parallel_reduce(
      "spsph::kinetic_energy", Kokkos::RangePolicy<Exec>(0, velocity.extent(0)),
      KOKKOS_LAMBDA(const int i, double& e) {
        double u2 = 0;
        for (int d = 0; d < Dim; ++d) u2 += velocity(i, d) * velocity(i, d);
        e += 0.5 * mass(i) * u2;
      },
      sum);
  return sum;
}

/// flow.csv (time, kinetic_energy, front_x, max_height, fracture_gaps at every frame),
/// free_surface.csv (time, x, height per dx-wide bin at every frame), and the summary metrics of
/// core/FlowMetrics.hpp: run-out, stop time (kinetic energy below 1e-3 of its peak), fracture count.
class FlowTracker {
 public:
  FlowTracker(const std::filesystem::path& directory, double dx)
      : dx_(dx),
        flow_(directory / "flow.csv", {"kinetic_energy", "front_x", "max_height", "fracture_gaps", "clumped_nodes"}),
        surface_(directory / "free_surface.csv", {"x", "height"}) {}

  /// Every step: the kinetic energy's peak and the stop time.
  void track_energy(double time, double kinetic) {
    kinetic_ = kinetic;
    if (kinetic > peak_) {
      peak_ = kinetic, peak_time_ = time;
      stop_time_ = std::numeric_limits<double>::quiet_NaN();
    } else if (std::isnan(stop_time_) && kinetic < 1e-3 * peak_) {
      stop_time_ = time;
    }
  }

  /// Every frame: positions as x0, y0, x1, y1, ...
  void record_frame(double time, const std::vector<double>& xy) {
    profile_ = free_surface_profile(xy, dx_);
    double top = -std::numeric_limits<double>::infinity();
    for (std::size_t b = 0; b < profile_.height.size(); ++b) {
      if (std::isnan(profile_.height[b])) continue;
      surface_.write(time, {profile_.x0 + (b + 0.5) * dx_, profile_.height[b]});
      top = std::max(top, profile_.height[b]);
    }
    front_ = front_position(xy, 2 * dx_);
    if (std::isnan(initial_front_)) initial_front_ = front_;
    gaps_ = count_interior_gaps(xy, 2 * dx_, 2.5 * dx_);
    max_gaps_ = std::max(max_gaps_, gaps_);
    if (gaps_ > 0 && std::isnan(fracture_time_)) fracture_time_ = time;
    clumped_ = count_clumped_nodes(xy, 0.5 * dx_);
    max_clumped_ = std::max(max_clumped_, clumped_);
    if (clumped_ > 0 && std::isnan(clumping_time_)) clumping_time_ = time;
    flow_.write(time, {kinetic_, front_, top, static_cast<double>(gaps_), static_cast<double>(clumped_)});
  }

  void close() {
    flow_.close();
    surface_.close();
  }

  void add_to(io::RunSummary& summary) const {
    summary.metrics.push_back({"front_x", front_});
    summary.metrics.push_back({"runout", front_ - initial_front_});
    summary.metrics.push_back({"peak_kinetic_energy", peak_});
    summary.metrics.push_back({"peak_kinetic_energy_time", peak_time_});
    summary.metrics.push_back({"stop_time", stop_time_});
    summary.metrics.push_back({"fracture_gaps", static_cast<double>(gaps_)});
    summary.metrics.push_back({"fracture_gaps_max", static_cast<double>(max_gaps_)});
    summary.metrics.push_back({"fracture_time", fracture_time_});
    summary.metrics.push_back({"clumped_nodes", static_cast<double>(clumped_)});
    summary.metrics.push_back({"clumped_nodes_max", static_cast<double>(max_clumped_)});
    summary.metrics.push_back({"clumping_time", clumping_time_});
    std::vector<double> x, h;
    for (std::size_t b = 0; b < profile_.height.size(); ++b)
      if (!std::isnan(profile_.height[b])) x.push_back(profile_.x0 + (b + 0.5) * dx_), h.push_back(profile_.height[b]);
    summary.series.push_back({"free_surface_x", x});
    summary.series.push_back({"free_surface_height", h});
  }

 private:
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double dx_;
  io::ProbeWriter flow_, surface_;
  FreeSurfaceProfile profile_;
  double kinetic_ = 0, peak_ = 0, peak_time_ = nan, stop_time_ = nan;
  double front_ = nan, initial_front_ = nan, fracture_time_ = nan, clumping_time_ = nan;
  long gaps_ = 0, max_gaps_ = 0, clumped_ = 0, max_clumped_ = 0;
};

// ---- progress -----------------------------------------------------------------------------------

std::string format_duration(double seconds) {
  std::ostringstream s;
  if (seconds < 60)
    s << std::fixed << std::setprecision(1) << seconds << " s";
  else
    s << static_cast<long>(seconds) / 60 << " min " << static_cast<long>(seconds) % 60 << " s";
  return s.str();
}

// ---- the run ------------------------------------------------------------------------------------

/// Stress-points of motion (D)/(E) that take the nodes' XSPH moves (stress_points.xsph).
bool stress_points_move_with_xsph(const io::CaseConfig& config) {
  const auto motion = config.stress_points.motion;
  return config.method.xsph_epsilon > 0 && config.stress_points.xsph &&
         (motion == io::StressPointMotionRule::InterpolatedVelocity ||
          motion == io::StressPointMotionRule::ConcentrationCriterion);
}

std::string method_description(const io::CaseConfig& config) {
  if (config.method.method == io::Method::StandardSph) return "standard_sph";
  const auto& sp = config.stress_points;
  return std::string("stress_particle_sph, ") + io::to_string(sp.approach) + " " + sp.configuration + ", " +
         io::to_string(sp.transfer) + " transfer" +
         (config.method.cspm ? std::string(", CSPM (") + io::to_string(sp.cspm) + ")" : std::string()) +
         (config.method.update_positions ? std::string(", stress-points ") + io::to_string(sp.motion) : std::string()) +
         (stress_points_move_with_xsph(config) ? std::string(" (XSPH)") : std::string());
}

/// Nearest particle (host positions) to `point`; returns its index and distance.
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

/// The time loop, output and summary, shared by both methods (the solver is built by the caller).
template <int Dim, class Solver>
RunResult run_solver(const io::CaseConfig& config, const RunOptions& options, Solver& solver, double dt,
                     const NodeSet<Dim, Kokkos::HostSpace>& host_nodes) {
  std::ostream* log = options.log;
  // Probes: the particle of the probe's set nearest to each point at t = 0. Node probes and
  // stress-point probes are gathered separately, then merged in case-file order.
  const std::size_t np = config.probes.size();
  std::vector<std::string> probe_names;
  std::vector<std::size_t> node_probe_slot, point_probe_slot;  // position of each in the CSV row
  std::vector<int> node_probe_particle, node_probe_code, point_probe_particle, point_probe_code;
  bool node_probes_need_interpolation = false;  // a node stress / eps_p probe in Stress-Particle SPH
  {
    const auto sp_positions =
        Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), stress_point_positions<Dim>(solver));
    for (std::size_t p = 0; p < np; ++p) {
      const auto& probe = config.probes[p];
      const bool on_points = probe.set == "stress_points";
      const int code = probe_code<Dim>(probe.field);
      if (code < 0)
        throw CaseSetupError("probe '" + probe.name + "': field '" + probe.field + "' is not available in " +
                             std::to_string(Dim) + "D");
      if (on_points && code >= ProbeDisplacement)
        throw CaseSetupError("probe '" + probe.name + "': field '" + probe.field +
                             "' is a node quantity; use set = \"nodes\"");
      const auto [best, distance] = on_points ? nearest_particle<Dim>(sp_positions, probe.point)
                                              : nearest_particle<Dim>(host_nodes.position, probe.point);
      if (best < 0) throw CaseSetupError("probe '" + probe.name + "': the " + probe.set + " set is empty");
      (on_points ? point_probe_slot : node_probe_slot).push_back(p);
      (on_points ? point_probe_particle : node_probe_particle).push_back(best);
      (on_points ? point_probe_code : node_probe_code).push_back(code);
      if (!on_points && stress_point_count(solver) > 0 && code >= ProbeStress && code < ProbePosition)
        node_probes_need_interpolation = true;
      probe_names.push_back(probe.name);
      if (log)
        *log << "probe " << probe.name << ": " << probe.field << " at " << (on_points ? "stress-point " : "node ")
             << best << " (" << distance << " m from the requested point)\n";
    }
  }
  auto to_device = [](const std::vector<int>& v, const char* label) {
    IndexField<MS> d(std::string(label), v.size());
    const auto h = Kokkos::create_mirror_view(d);
    for (std::size_t i = 0; i < v.size(); ++i) h(i) = v[i];
    Kokkos::deep_copy(d, h);
    return d;
  };
  const auto node_probe_particle_d = to_device(node_probe_particle, "probes.node_particle");
  const auto node_probe_code_d = to_device(node_probe_code, "probes.node_code");
  const auto point_probe_particle_d = to_device(point_probe_particle, "probes.point_particle");
  const auto point_probe_code_d = to_device(point_probe_code, "probes.point_code");
  Kokkos::View<double*, MS> node_probe_values("probes.node_values", node_probe_slot.size()),
      point_probe_values("probes.point_values", point_probe_slot.size());

  const double end_time = options.end_time.value_or(config.time.end_time);
  long max_steps = options.max_steps.value_or(config.time.max_steps);
  const long steps_to_end = static_cast<long>(std::ceil(end_time / dt - 1e-9));
  const long total_steps = max_steps > 0 ? std::min(max_steps, steps_to_end) : steps_to_end;

  std::filesystem::create_directories(options.output_directory);
  io::FrameWriter frames(options.output_directory, "output");
  io::ProbeWriter probes(options.output_directory / "probes.csv", probe_names);
  // Per-probe statistics for summary.json: final, min, max, and the first time the value left zero
  // (for eps_p probes that is the onset of plastic flow there, e.g. the slope's failure time).
  std::vector<double> probe_min(np, std::numeric_limits<double>::infinity()),
      probe_max(np, -std::numeric_limits<double>::infinity()), probe_last(np, 0.0),
      probe_first_nonzero(np, std::numeric_limits<double>::quiet_NaN());
  std::vector<double> row(np);
  auto write_probes = [&]() {
    if (np == 0) return;
    if (node_probes_need_interpolation) refresh_for_output(solver);
    if (!node_probe_slot.empty())
      gather_probes<Dim>(node_probe_particle_d, node_probe_code_d, solver.nodes().velocity, solver.nodes().position,
                         solver.displacement(), node_stress_of(solver), node_plastic_strain_of(solver),
                         node_probe_values);
    if (!point_probe_slot.empty())
      gather_stress_point_probes<Dim>(solver, point_probe_particle_d, point_probe_code_d, point_probe_values);
    const auto hn = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), node_probe_values);
    const auto hp = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), point_probe_values);
    for (std::size_t k = 0; k < node_probe_slot.size(); ++k) row[node_probe_slot[k]] = hn(k);
    for (std::size_t k = 0; k < point_probe_slot.size(); ++k) row[point_probe_slot[k]] = hp(k);
    probes.write(solver.time(), row);
    for (std::size_t p = 0; p < np; ++p) {
      probe_min[p] = std::min(probe_min[p], row[p]);
      probe_max[p] = std::max(probe_max[p], row[p]);
      probe_last[p] = row[p];
      if (std::isnan(probe_first_nonzero[p]) && row[p] != 0) probe_first_nonzero[p] = solver.time();
    }
  };
  std::optional<FlowTracker> flow;
  if (Dim == 2 && config.method.update_positions) flow.emplace(options.output_directory, config.dx);
  auto write_frame = [&]() {
    refresh_for_output(solver);
    frames.write_frame(solver.steps(), solver.time(), frames_of<Dim>(solver));
    if (flow) flow->record_frame(solver.time(), flatten(solver.nodes().position));
  };
  auto track_energy = [&]() {
    if (flow)
      flow->track_energy(solver.time(), total_kinetic_energy<Dim>(solver.nodes().velocity, solver.nodes().mass));
  };

  if (log)
    *log << "case " << config.name << ": " << host_nodes.size() << " nodes, " << Dim << "D, "
         << io::to_string(config.material.model) << ", " << method_description(config)
         << (stress_point_count(solver) > 0 ? " (" + std::to_string(stress_point_count(solver)) + " stress-points)"
                                            : "")
         << ", dt = " << dt << " s, " << total_steps << " steps to t = " << std::min(end_time, total_steps * dt)
         << (total_steps < steps_to_end ? " s (--max-steps)" : " s") << ", on " << Exec::name() << " ("
         << Exec().concurrency() << " threads)\n";

  track_energy();
  write_frame();
  write_probes();
  const double output_interval = config.time.output_interval;
  double next_output = output_interval > 0 ? output_interval : std::numeric_limits<double>::infinity();
  long last_frame_step = 0;
  const auto start = Clock::now();
  auto last_report = start;
  for (long s = 0; s < total_steps; ++s) {
    solver.step();
    track_energy();
    write_probes();
    if (solver.time() >= next_output - 1e-9 * dt) {
      write_frame();
      last_frame_step = solver.steps();
      while (next_output <= solver.time() + 1e-9 * dt) next_output += output_interval;
    }
    if (log) {
      const auto now = Clock::now();
      const double since = std::chrono::duration<double>(now - last_report).count();
      const bool done = s + 1 == total_steps;
      if (since > (options.live_progress ? 0.25 : 10.0) || done) {
        const double elapsed = std::chrono::duration<double>(now - start).count();
        const double rate = (s + 1) / std::max(elapsed, 1e-9);
        std::ostringstream line;
        line << "step " << (s + 1) << "/" << total_steps << "  t = " << std::setprecision(6) << solver.time() << " s  "
             << std::fixed << std::setprecision(1) << 100.0 * (s + 1) / total_steps << "%  ETA "
             << format_duration((total_steps - s - 1) / rate) << "  " << std::scientific << std::setprecision(2)
             << rate * static_cast<double>(host_nodes.size()) << " node-steps/s";
        if (options.live_progress)
          *log << "\r" << line.str() << (done ? "\n" : "") << std::flush;
        else
          *log << line.str() << "\n";
        last_report = now;
      }
    }
  }
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  if (last_frame_step != solver.steps()) write_frame();
  probes.close();
  if (flow) flow->close();
  frames.close();

  RunResult result;
  result.output_directory = options.output_directory;
  io::RunSummary& summary = result.summary;
  summary.case_name = config.name;
  summary.backend = Exec::name();
  summary.threads = static_cast<int>(Exec().concurrency());
  summary.n_nodes = host_nodes.size();
  summary.n_stress_points = stress_point_count(solver);
  summary.steps = solver.steps();
  summary.final_time = solver.time();
  summary.wall_seconds = wall;
  summary.node_steps_per_s = wall > 0 ? static_cast<double>(host_nodes.size()) * solver.steps() / wall : 0;
  summary.extra_strings = {{"method", io::to_string(config.method.method)},
                           {"material", io::to_string(config.material.model)},
                           {"kernel", config.method.kernel},
                           {"method_details", method_description(config)},
                           {"source", config.source},
                           {"spsph_version", build_info().spsph_version}};
  // Generic metrics; case-specific ones come from the probes (probe.<name>.final/min/max).
  refresh_for_output(solver);
  const auto u = flatten(solver.nodes().velocity), disp = flatten(solver.displacement()),
             m = flatten(solver.nodes().mass), eps = flatten(node_plastic_strain_of(solver));
  double kinetic = 0, max_disp = 0, max_eps = 0, momentum[3] = {};
  for (std::size_t i = 0; i < host_nodes.size(); ++i) {
    double d2 = 0, u2 = 0;
    for (int d = 0; d < Dim; ++d) {
      d2 += std::pow(disp[i * Dim + d], 2);
      u2 += std::pow(u[i * Dim + d], 2);
      momentum[d] += m[i] * u[i * Dim + d];
    }
    kinetic += 0.5 * m[i] * u2;
    max_disp = std::max(max_disp, std::sqrt(d2));
    max_eps = std::max(max_eps, eps[i]);
  }
  summary.metrics = {{"dt", dt},
                     {"kinetic_energy", kinetic},
                     {"max_displacement", max_disp},
                     {"max_plastic_strain", max_eps},
                     {"momentum_x", momentum[0]}};
  if constexpr (Dim >= 2) {
    summary.metrics.push_back({"momentum_y", momentum[1]});
    // RMS deviation of sigma_yy from its linear-MLS smoothing (h = 1.5 dx) on the stress carriers.
    summary.metrics.push_back({"syy_roughness", syy_roughness(solver, config.dx)});
  }
  if (flow) flow->add_to(summary);
  for (std::size_t p = 0; p < np; ++p) {
    const std::string key = "probe." + probe_names[p] + ".";
    summary.metrics.push_back({key + "final", probe_last[p]});
    summary.metrics.push_back({key + "min", probe_min[p]});
    summary.metrics.push_back({key + "max", probe_max[p]});
    summary.metrics.push_back({key + "first_nonzero_time", probe_first_nonzero[p]});
    // With a time-reduced strength (Eq. (5.1)), the strength when plastic flow reached an eps_p
    // probe: Y_failure of the factor of stability FoS = Y_failure / (sqrt(3) rho g H), Eq. (5.2).
    const auto& mat = config.material;
    if (config.probes[p].field == "eps_p" && mat.model == io::MaterialModel::PerzynaVonMises &&
        mat.strength_reduction_rate > 0 && !std::isnan(probe_first_nonzero[p]))
      summary.metrics.push_back({key + "strength_at_first_yield",
                                 (1 - mat.strength_reduction_rate * probe_first_nonzero[p]) * mat.yield_stress});
  }
  io::write_summary_json(options.output_directory / "summary.json", summary);
  if (log) {
    *log << "done: " << solver.steps() << " steps in " << format_duration(wall) << " (" << std::scientific
         << std::setprecision(3) << summary.node_steps_per_s << " node-steps/s)\n"
         << std::defaultfloat << "output: " << options.output_directory.string() << "/ (output.xmf opens in ParaView; "
         << "probes.csv; summary.json)\n";
  }
  return result;
}

/// The nodes (host copy for probes and selectors, device copy for the solver) and the boundary
/// constraints of a case; logs the size of each boundary group.
template <int Dim>
struct NodeSetUp {
  NodeSet<Dim, Kokkos::HostSpace> host_nodes;
  NodeSet<Dim, MS> nodes;
  NodeConstraints<Dim, MS> constraints;
};

template <int Dim>
NodeSetUp<Dim> set_up_nodes(const io::CaseConfig& config, const RunOptions& options) {
  NodeSetUp<Dim> s;
  s.host_nodes = build_nodes<Dim>(config);
  std::vector<std::size_t> group_sizes;
  s.constraints = build_constraints<Dim>(config, s.host_nodes, group_sizes);
  if (options.log)
    for (std::size_t g = 0; g < group_sizes.size(); ++g)
      *options.log << "boundary " << config.boundaries[g].name << ": " << group_sizes[g] << " nodes\n";
  s.nodes = copy_nodes_to<MS>(s.host_nodes);
  return s;
}

/// The dummy-node walls of a case ([[wall]]), on the node lattice of the first node, with the
/// largest neighbour radius a solver asks for (support plus the Verlet skin).
template <int Dim, class Kernel>
DummyWalls<Dim, MS> build_walls(const io::CaseConfig& config, const NodeSet<Dim, Kokkos::HostSpace>& host_nodes,
                                const Kernel& kernel, std::ostream* log) {
  if (config.walls.empty()) return {};
  if constexpr (Dim != 2) {
    throw CaseSetupError(config.source + ": wall: dummy-node walls are implemented in 2D only");
  } else {
    const Real radius = (1 + StandardSphSettings<Dim>{}.neighbour_skin) * kernel.support_radius();
    DummyNodeSet<2, Kokkos::HostSpace> all;
    std::vector<WallSegment> all_segments;
    std::vector<DummyNodeSet<2, Kokkos::HostSpace>> parts;
    std::size_t total = 0;
    const std::array<Real, 2> origin{host_nodes.position(0, 0), host_nodes.position(0, 1)};
    double beta_max = config.walls.front().beta_max;
    for (std::size_t w = 0; w < config.walls.size(); ++w) {
      const auto& wc = config.walls[w];
      std::vector<std::array<Real, 2>> points(wc.points.begin(), wc.points.end());
      std::vector<WallSegment> segments;
      try {
        segments = wall_segments({points});
      } catch (const std::invalid_argument& e) {
        throw CaseSetupError(config.source + ": wall[" + std::to_string(w) + "]: " + e.what());
      }
      if (wc.beta_max != beta_max)
        throw CaseSetupError(config.source + ": wall[" + std::to_string(w) +
                             "].beta_max: all walls must use the same beta_max");
      parts.push_back(make_dummy_nodes(segments, config.dx, wc.layers, origin, config.material.density));
      total += parts.back().size();
      all_segments.insert(all_segments.end(), segments.begin(), segments.end());
      if (log) *log << "wall " << wc.name << ": " << parts.back().size() << " dummy nodes\n";
    }
    all = DummyNodeSet<2, Kokkos::HostSpace>(total);
    std::size_t offset = 0;
    for (const auto& part : parts) {
      for (std::size_t k = 0; k < part.size(); ++k) {
        for (int d = 0; d < 2; ++d) all.position(offset + k, d) = part.position(k, d);
        all.mass(offset + k) = part.mass(k);
        all.density(offset + k) = part.density(k);
        all.wall_distance(offset + k) = part.wall_distance(k);
      }
      offset += part.size();
    }
    // Two walls meeting at a corner both fill its region: keep one dummy per lattice point.
    std::vector<std::size_t> keep;
    std::vector<std::pair<long long, long long>> seen;
    for (std::size_t k = 0; k < all.size(); ++k) {
      const auto key = std::make_pair(std::llround((all.position(k, 0) - origin[0]) / config.dx),
                                      std::llround((all.position(k, 1) - origin[1]) / config.dx));
      if (std::find(seen.begin(), seen.end(), key) != seen.end()) continue;
      seen.push_back(key);
      keep.push_back(k);
    }
    DummyNodeSet<2, Kokkos::HostSpace> unique(keep.size());
    for (std::size_t q = 0; q < keep.size(); ++q) {
      const std::size_t k = keep[q];
      for (int d = 0; d < 2; ++d) unique.position(q, d) = all.position(k, d);
      unique.mass(q) = all.mass(k);
      unique.density(q) = all.density(k);
      // d_B to the nearest of all walls.
      unique.wall_distance(q) = -signed_distance_to_walls(all_segments, all.position(k, 0), all.position(k, 1));
      if (!(unique.wall_distance(q) > 0)) unique.wall_distance(q) = all.wall_distance(k);
    }
    DummyWalls<Dim, MS> walls(Exec(), all_segments, unique, beta_max, radius);
    std::vector<WallSegment> repulsive;
    double repulsive_c = 0;
    for (std::size_t w = 0; w < config.walls.size(); ++w)
      if (config.walls[w].repulsive_force) {
        std::vector<std::array<Real, 2>> points(config.walls[w].points.begin(), config.walls[w].points.end());
        const auto segments = wall_segments({points});
        repulsive.insert(repulsive.end(), segments.begin(), segments.end());
        repulsive_c = std::max(repulsive_c, config.walls[w].repulsive_sound_speed);
      }
    // c of Eq. (4.66): the material's sqrt(E / rho) unless given. With the AV's 600 m/s the force
    // near a wall, 0.01 c^2 / r ~ 1e5 m/s^2 at r = dx/2, launches the nodes of the bottom row.
    if (repulsive_c == 0) repulsive_c = make_elastic(config.material).sound_speed(config.material.density);
    if (!repulsive.empty())
      walls.enable_repulsive_force(Exec(), repulsive, repulsive_c, config.dx, smoothing_length(config));
    return walls;
  }
}

/// The settings both solvers share: dt, h, AV, damping, gravity and its ramp.
template <int Dim, class Settings>
void set_common_settings(const io::CaseConfig& config, Settings& settings) {
  settings.dt = case_time_step(config);
  settings.smoothing_length = smoothing_length(config);
  settings.av_alpha = config.method.av_alpha;
  settings.av_beta = config.method.av_beta;
  settings.av_sound_speed = config.method.av_sound_speed;
  settings.damping = config.method.damping;
  for (int d = 0; d < Dim; ++d) settings.gravity[d] = config.gravity.acceleration[d];
  settings.gravity_ramp_time = config.gravity.ramp_time;
}

template <int Dim, class Material, class Kernel>
RunResult run_standard(const io::CaseConfig& config, const RunOptions& options, const Material& material,
                       const Kernel& kernel) {
  const auto set_up = set_up_nodes<Dim>(config, options);
  const auto& host_nodes = set_up.host_nodes;
  StandardSphSettings<Dim> settings;
  set_common_settings<Dim>(config, settings);
  settings.cspm = config.method.cspm;
  settings.continuity_density = config.method.density == io::DensityMode::Continuity;
  settings.update_positions = config.method.update_positions;
  settings.xsph_epsilon = config.method.xsph_epsilon;
  if (config.method.artificial_stress.enabled) {
    settings.artificial_stress_epsilon = config.method.artificial_stress.epsilon;
    settings.artificial_stress_exponent = config.method.artificial_stress.exponent;
    settings.lattice_spacing = config.dx;
  }
  if (config.method.particle_shifting.enabled) {
    settings.particle_shifting = true;
    settings.shifting.coefficient = config.method.particle_shifting.coefficient;
    settings.shifting.max_shift = config.method.particle_shifting.max_shift;
  }

  StandardSphSolver<Dim, Material, Kernel, Exec> solver(set_up.nodes, material, kernel, settings, set_up.constraints);
  const auto walls = build_walls<Dim>(config, host_nodes, kernel, options.log);
  if (walls.active()) solver.set_walls(walls);

  return run_solver<Dim>(config, options, solver, settings.dt, host_nodes);
}

template <int Dim>
StressPointSet<Dim, MS> build_stress_points(const io::CaseConfig& config, const NodeSet<Dim, MS>& nodes) {
  const auto& sp = config.stress_points;
  try {
    if (sp.approach == io::StressPointApproach::Outside) {
      StressPointLayoutOptions layout;
      layout.offset_fraction = sp.offset;
      return make_outside_stress_points<Dim, MS>(nodes, config.dx, parse_outside_configuration(sp.configuration),
                                                 layout);
    }
    // Inside: the quads of every block (node-centred lattices), concatenated.
    std::vector<StressPointSet<Dim, Kokkos::HostSpace>> parts;
    std::size_t total = 0;
    for (const auto& bc : config.blocks) {
      LatticeBlock<Dim> block;
      for (int d = 0; d < Dim; ++d) {
        block.origin[d] = bc.origin[d];
        block.count[d] = bc.count[d];
      }
      block.spacing = config.dx;
      block.density = config.material.density;
      parts.push_back(make_inside_stress_points<Dim, Kokkos::HostSpace>(
          block, parse_inside_configuration(sp.configuration == "SP2_reflected" ? "SP2Reflected" : sp.configuration)));
      total += parts.back().size();
    }
    StressPointSet<Dim, Kokkos::HostSpace> all(total);
    std::size_t offset = 0;
    for (const auto& part : parts) {
      for (std::size_t j = 0; j < part.size(); ++j) {
        for (int d = 0; d < Dim; ++d) all.position(offset + j, d) = part.position(j, d);
        all.mass(offset + j) = part.mass(j);
        all.density(offset + j) = part.density(j);
      }
      offset += part.size();
    }
    StressPointSet<Dim, MS> out(total);
    Kokkos::deep_copy(out.position, all.position);
    Kokkos::deep_copy(out.mass, all.mass);
    Kokkos::deep_copy(out.density, all.density);
    return out;
  } catch (const std::invalid_argument& e) {
    throw CaseSetupError(config.source + ": stress_points: " + e.what());
  }
}

template <int Dim, class Material, class Kernel>
RunResult run_stress_particle(const io::CaseConfig& config, const RunOptions& options, const Material& material,
                              const Kernel& kernel) {
  const auto set_up = set_up_nodes<Dim>(config, options);
  const auto points = build_stress_points<Dim>(config, set_up.nodes);
  StressParticleSettings<Dim> settings;
  set_common_settings<Dim>(config, settings);
  settings.update_positions = config.method.update_positions;
  settings.xsph_epsilon = config.method.xsph_epsilon;
  switch (config.stress_points.motion) {
    case io::StressPointMotionRule::Fixed:
      settings.point_motion = StressPointMotion::Fixed;
      break;
    case io::StressPointMotionRule::FollowNode:
      settings.point_motion = StressPointMotion::FollowNode;
      break;
    case io::StressPointMotionRule::InterpolatedVelocity:
      settings.point_motion = StressPointMotion::InterpolatedVelocity;
      break;
    case io::StressPointMotionRule::ConcentrationCriterion:
      settings.point_motion = StressPointMotion::ConcentrationCriterion;
      break;
    case io::StressPointMotionRule::VelocityVector:
      settings.point_motion = StressPointMotion::VelocityVector;
      break;
  }
  const auto& spc = config.stress_points;
  settings.concentration_threshold = spc.concentration_threshold;
  settings.point_xsph = spc.xsph;
  settings.velocity_vector_radius = spc.offset * config.dx;
  settings.lattice_spacing = config.dx;
  settings.motion_filter_distance = spc.motion_filter_distance * config.dx;
  settings.motion_filter_steps = static_cast<int>(spc.motion_filter_steps);
  const auto which = config.stress_points.cspm;
  settings.cspm_divergence = config.method.cspm && which != io::StressPointCspm::VelocityGradient;
  settings.cspm_velocity_gradient = config.method.cspm && which != io::StressPointCspm::Divergence;
  switch (config.stress_points.transfer) {
    case io::StressPointTransfer::OwnerAverage:
      settings.transfer = NodeStressPointTransfer::OwnerAverage;
      settings.points_per_node =
          stress_points_per_node(parse_outside_configuration(config.stress_points.configuration));
      break;
    case io::StressPointTransfer::Average:
      settings.interpolation = InterpolationMethod::Average;
      break;
    case io::StressPointTransfer::Mls:
      settings.interpolation = InterpolationMethod::Mls;
      break;
    case io::StressPointTransfer::Shepard:
      settings.interpolation = InterpolationMethod::Shepard;
      break;
  }
  const bool outside_moving =
      config.stress_points.approach == io::StressPointApproach::Outside && config.method.update_positions && Dim == 2;
  settings.adaptation.boundary = outside_moving && spc.boundary_adaptation && !config.walls.empty();
  settings.adaptation.boundary_speed = spc.adaptation_speed;
  settings.adaptation.isolated = outside_moving && spc.isolated_adaptation;
  StressParticleSolver<Dim, Material, Kernel, Exec> solver(set_up.nodes, points, material, kernel, settings,
                                                           set_up.constraints);
  const auto walls = build_walls<Dim>(config, set_up.host_nodes, kernel, options.log);
  if (walls.active()) solver.set_walls(walls);
  return run_solver<Dim>(config, options, solver, settings.dt, set_up.host_nodes);
}

template <int Dim, class Material>
RunResult dispatch_kernel(const io::CaseConfig& config, const RunOptions& options, const Material& material) {
  const Real h = smoothing_length(config);
  const bool sp = config.method.method == io::Method::StressParticleSph;
  if (parse_kernel_type(config.method.kernel) == KernelType::WendlandC2) {
    if (sp) return run_stress_particle<Dim>(config, options, material, WendlandC2Kernel<Dim>(h));
    return run_standard<Dim>(config, options, material, WendlandC2Kernel<Dim>(h));
  }
  if (sp) return run_stress_particle<Dim>(config, options, material, CubicSplineKernel<Dim>(h));
  return run_standard<Dim>(config, options, material, CubicSplineKernel<Dim>(h));
}

template <int Dim>
RunResult dispatch_material(const io::CaseConfig& config, const RunOptions& options) {
  const auto& m = config.material;
  const LinearElastic elastic = make_elastic(m);
  switch (m.model) {
    case io::MaterialModel::LinearElastic:
      return dispatch_kernel<Dim>(config, options, elastic);
    case io::MaterialModel::DruckerPrager: {
      if constexpr (Dim == 1) break;
      DruckerPrager dp;
      dp.elastic = elastic;
      dp.cohesion = m.cohesion;
      dp.friction_angle = m.friction_angle;
      dp.dilatancy_angle = m.dilatancy_angle;
      return dispatch_kernel<Dim>(config, options, dp);
    }
    case io::MaterialModel::PerzynaVonMises: {
      if constexpr (Dim == 1) break;
      PerzynaVonMises vp;
      vp.elastic = elastic;
      vp.yield_stress = m.yield_stress;
      vp.fluidity = m.fluidity;
      vp.rate_exponent = m.rate_exponent;
      vp.softening_modulus = m.softening_modulus;
      vp.strength_reduction_rate = m.strength_reduction_rate;
      return dispatch_kernel<Dim>(config, options, vp);
    }
  }
  throw CaseSetupError(std::string("material.model = \"") + io::to_string(m.model) +
                       "\" is not available in 1D (1D bars are linear elastic, uniaxial stress)");
}

}  // namespace

double case_time_step(const io::CaseConfig& config) {
  const double c = sound_speed(config), h = smoothing_length(config);
  const double limit = h / c;  // Courant number 1, Eq. (4.117)
  if (!config.time.dt) return config.time.courant * h / c;
  const double dt = *config.time.dt;
  const double courant = c * dt / h;
  if (courant > 1 && !config.time.force_dt) {
    std::ostringstream msg;
    msg << config.source << ": time.dt: " << dt << " s gives a Courant number c dt / h = " << courant
        << " > 1 (c = " << c << " m/s, h = " << h << " m; stable dt <= " << limit
        << " s); lower it or set time.force_dt = true";
    throw CaseSetupError(msg.str());
  }
  return dt;
}

void check_case_supported(const io::CaseConfig& config) {
  if (config.method.method != io::Method::StressParticleSph) return;
  auto refuse = [&](const std::string& key, const std::string& problem) {
    throw CaseSetupError(config.source + ": " + key + ": " + problem);
  };
  const auto& me = config.method;
  if (me.density == io::DensityMode::Continuity)
    refuse("method.density", "stress_particle_sph supports constant density only (as in every thesis case)");
  if (config.stress_points.approach == io::StressPointApproach::Inside)
    for (std::size_t b = 0; b < config.blocks.size(); ++b)
      if (config.blocks[b].placement != io::Placement::NodeCentred)
        refuse("block[" + std::to_string(b) + "].placement",
               "the inside approach puts stress-points in the quads between nodes and needs node_centred blocks");
}

RunResult run_case(const io::CaseConfig& config, const RunOptions& options) {
  check_case_supported(config);
  case_time_step(config);  // refuse before anything is written
  switch (config.dim) {
    case 1:
      return dispatch_material<1>(config, options);
    case 2:
      return dispatch_material<2>(config, options);
    case 3:
      return dispatch_material<3>(config, options);
  }
  throw CaseSetupError(config.source + ": dim: must be 1, 2 or 3");
}

}  // namespace spsph
