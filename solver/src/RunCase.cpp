#include <spsph/core/BuildInfo.hpp>
#include <spsph/core/Lattice.hpp>
#include <spsph/core/SmoothingKernel.hpp>
#include <spsph/core/materials/DruckerPrager.hpp>
#include <spsph/core/materials/LinearElastic.hpp>
#include <spsph/core/materials/PerzynaVonMises.hpp>
#include <spsph/io/FrameWriter.hpp>
#include <spsph/io/Names.hpp>
#include <spsph/io/ProbeWriter.hpp>
#include <spsph/solver/RunCase.hpp>
#include <spsph/solver/StandardSphSolver.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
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

double sound_speed(const io::CaseConfig& config) {
  return make_elastic(config.material).sound_speed(config.material.density);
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

template <int Dim, class StressView>
void gather_probes(const IndexField<MS>& particle, const IndexField<MS>& code, const VectorField<Dim, MS>& velocity,
                   const VectorField<Dim, MS>& position, const VectorField<Dim, MS>& displacement,
                   const StressView& stress, const ScalarField<MS>& plastic, const Kokkos::View<double*, MS>& out) {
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
  frame.fields.push_back({"stress", StressLayout<Dim>::count, flatten(solver.stress()), io::FieldKind::Components});
  frame.fields.push_back({"plastic_strain", 1, flatten(solver.plastic_strain()), io::FieldKind::Auto});
  frame.fields.push_back({"density", 1, flatten(nodes.density), io::FieldKind::Auto});
  return frame;
}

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

template <int Dim, class Material, class Kernel>
RunResult run_standard(const io::CaseConfig& config, const RunOptions& options, const Material& material,
                       const Kernel& kernel) {
  std::ostream* log = options.log;
  const auto host_nodes = build_nodes<Dim>(config);
  std::vector<std::size_t> group_sizes;
  auto constraints = build_constraints<Dim>(config, host_nodes, group_sizes);
  if (log)
    for (std::size_t g = 0; g < group_sizes.size(); ++g)
      *log << "boundary " << config.boundaries[g].name << ": " << group_sizes[g] << " nodes\n";
  const auto nodes = copy_nodes_to<MS>(host_nodes);

  StandardSphSettings<Dim> settings;
  settings.dt = case_time_step(config);
  settings.smoothing_length = smoothing_length(config);
  settings.av_alpha = config.method.av_alpha;
  settings.av_beta = config.method.av_beta;
  settings.damping = config.method.damping;
  for (int d = 0; d < Dim; ++d) settings.gravity[d] = config.gravity.acceleration[d];
  settings.gravity_ramp_time = config.gravity.ramp_time;
  settings.cspm = config.method.cspm;
  settings.continuity_density = config.method.density == io::DensityMode::Continuity;
  settings.update_positions = config.method.update_positions;
  settings.xsph_epsilon = config.method.xsph_epsilon;

  StandardSphSolver<Dim, Material, Kernel, Exec> solver(nodes, material, kernel, settings, constraints);

  // Probes: the node nearest to each point at t = 0 (stress lives on the nodes in Standard SPH).
  const std::size_t np = config.probes.size();
  IndexField<MS> probe_particle("probes.particle", np), probe_code_view("probes.code", np);
  Kokkos::View<double*, MS> probe_values("probes.values", np);
  std::vector<std::string> probe_names;
  {
    auto particle_h = Kokkos::create_mirror_view(probe_particle);
    auto code_h = Kokkos::create_mirror_view(probe_code_view);
    for (std::size_t p = 0; p < np; ++p) {
      const auto& probe = config.probes[p];
      int best = -1;
      double best_r2 = std::numeric_limits<double>::max();
      for (std::size_t i = 0; i < host_nodes.size(); ++i) {
        double r2 = 0;
        for (int d = 0; d < Dim; ++d) r2 += std::pow(host_nodes.position(i, d) - probe.point[d], 2);
        if (r2 < best_r2) best_r2 = r2, best = static_cast<int>(i);
      }
      const int code = probe_code<Dim>(probe.field);
      if (best < 0 || code < 0)
        throw CaseSetupError("probe '" + probe.name + "': field '" + probe.field + "' is not available in " +
                             std::to_string(Dim) + "D");
      particle_h(p) = best;
      code_h(p) = code;
      probe_names.push_back(probe.name);
      if (log)
        *log << "probe " << probe.name << ": " << probe.field << " at node " << best << " (" << std::sqrt(best_r2)
             << " m from the requested point)\n";
    }
    Kokkos::deep_copy(probe_particle, particle_h);
    Kokkos::deep_copy(probe_code_view, code_h);
  }

  const double dt = settings.dt;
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
  auto write_probes = [&]() {
    if (np == 0) return;
    gather_probes<Dim>(probe_particle, probe_code_view, solver.nodes().velocity, solver.nodes().position,
                       solver.displacement(), solver.stress(), solver.plastic_strain(), probe_values);
    const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), probe_values);
    probes.write(solver.time(), std::vector<double>(h.data(), h.data() + np));
    for (std::size_t p = 0; p < np; ++p) {
      probe_min[p] = std::min(probe_min[p], h(p));
      probe_max[p] = std::max(probe_max[p], h(p));
      probe_last[p] = h(p);
      if (std::isnan(probe_first_nonzero[p]) && h(p) != 0) probe_first_nonzero[p] = solver.time();
    }
  };
  auto write_frame = [&]() {
    frames.write_frame(solver.steps(), solver.time(), std::vector<io::ParticleFrame>{node_frame<Dim>(solver)});
  };

  if (log)
    *log << "case " << config.name << ": " << host_nodes.size() << " nodes, " << Dim << "D, "
         << io::to_string(config.material.model) << ", standard_sph, dt = " << dt << " s, " << total_steps
         << " steps to t = " << std::min(end_time, total_steps * dt)
         << (total_steps < steps_to_end ? " s (--max-steps)" : " s") << ", on " << Exec::name() << " ("
         << Exec().concurrency() << " threads)\n";

  write_frame();
  write_probes();
  const double output_interval = config.time.output_interval;
  double next_output = output_interval > 0 ? output_interval : std::numeric_limits<double>::infinity();
  long last_frame_step = 0;
  const auto start = Clock::now();
  auto last_report = start;
  for (long s = 0; s < total_steps; ++s) {
    solver.step();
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
  frames.close();

  RunResult result;
  result.output_directory = options.output_directory;
  io::RunSummary& summary = result.summary;
  summary.case_name = config.name;
  summary.backend = Exec::name();
  summary.threads = static_cast<int>(Exec().concurrency());
  summary.n_nodes = host_nodes.size();
  summary.n_stress_points = 0;
  summary.steps = solver.steps();
  summary.final_time = solver.time();
  summary.wall_seconds = wall;
  summary.node_steps_per_s = wall > 0 ? static_cast<double>(host_nodes.size()) * solver.steps() / wall : 0;
  summary.extra_strings = {{"method", io::to_string(config.method.method)},
                           {"material", io::to_string(config.material.model)},
                           {"kernel", config.method.kernel},
                           {"source", config.source},
                           {"spsph_version", build_info().spsph_version}};
  // Generic metrics; case-specific ones come from the probes (probe.<name>.final/min/max).
  const auto u = flatten(solver.nodes().velocity), disp = flatten(solver.displacement()),
             m = flatten(solver.nodes().mass), eps = flatten(solver.plastic_strain());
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
  if constexpr (Dim >= 2) summary.metrics.push_back({"momentum_y", momentum[1]});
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

template <int Dim, class Material>
RunResult dispatch_kernel(const io::CaseConfig& config, const RunOptions& options, const Material& material) {
  const Real h = smoothing_length(config);
  if (parse_kernel_type(config.method.kernel) == KernelType::WendlandC2)
    return run_standard<Dim>(config, options, material, WendlandC2Kernel<Dim>(h));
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

RunResult run_case(const io::CaseConfig& config, const RunOptions& options) {
  if (config.method.method != io::Method::StandardSph)
    throw CaseSetupError(config.source + ": method.name: \"" + io::to_string(config.method.method) +
                         "\" is not available yet (Stress-Particle SPH arrives with issue 4); use \"standard_sph\"");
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
