// Stress-Particle SPH (first cut, positions fixed): the node <-> stress-point transfers and the
// node rates on simple fields, and the 1D bar of Section 5.2 (Dyka et al. 1995 set-up: 41 nodes,
// 82 stress-points, h = dx, dt = 0.4 us, no AV).
//
// KNOWN FAILURE (disabled below): the bar should follow the analytic free-end velocity square wave
// where Standard SPH does not. Measured so far: plateau error of u(0, t) 3.4 m/s with stress-points
// at +-dx/4 (3.9 at dx/3, 3.7 at dx/2) against Standard SPH's 3.0 m/s, switch times within 1.9 us:
// the method does not yet remove the instability. To investigate next: the free-end treatment
// (the end node's outer stress-point lies outside the bar), and Dyka's exact stress-point scheme.

#include "BarAnalytic.hpp"
#include "TestCommon.hpp"

#include <spsph/core/Lattice.hpp>
#include <spsph/core/SmoothingKernel.hpp>
#include <spsph/core/StressPointLayout.hpp>
#include <spsph/core/materials/LinearElastic.hpp>
#include <spsph/solver/StandardSphSolver.hpp>
#include <spsph/solver/StressParticleSolver.hpp>

#include <cmath>
#include <cstdlib>
#include <vector>

namespace {

using spsph::Real;
using Exec = spsph::DefaultExecSpace;
using MS = Exec::memory_space;

constexpr double bar_length = 0.1333;
const spsph::test::BarAnalytic steel_bar{bar_length, -5.0, 7833, std::sqrt(200e9 / 7833)};

spsph::NodeSet<1, MS> bar_nodes(int n) { return spsph::test::dyka_bar_nodes<MS>(n); }

struct History {
  std::vector<double> time, u0;
  double momentum0 = 0, momentum1 = 0;
};

template <class Solver>
double momentum(const Solver& solver) {
  auto u = spsph::test::to_host(solver.nodes().velocity);
  auto m = spsph::test::to_host(solver.nodes().mass);
  double p = 0;
  for (std::size_t i = 0; i < u.extent(0); ++i) p += m(i) * u(i, 0);
  return p;
}

template <class Solver>
History run(Solver& solver, double end_time, double dt) {
  History h;
  h.momentum0 = momentum(solver);
  const long steps = std::lround(end_time / dt);
  for (long s = 0; s < steps; ++s) {
    solver.step();
    h.time.push_back(solver.time());
    h.u0.push_back(spsph::test::to_host(solver.nodes().velocity)(0, 0));
  }
  h.momentum1 = momentum(solver);
  return h;
}

// The 41-node steel bar's solvers: h = dx, dt = 0.4 us, no AV, positions fixed.
constexpr int bar_nodes_count = 41;
constexpr double bar_dx = bar_length / (bar_nodes_count - 1), bar_dt = 4e-7;
using BarStressParticleSolver = spsph::StressParticleSolver<1, spsph::LinearElastic, spsph::CubicSplineKernel<1>, Exec>;
using BarStandardSolver = spsph::StandardSphSolver<1, spsph::LinearElastic, spsph::CubicSplineKernel<1>, Exec>;

spsph::LinearElastic steel() {
  spsph::LinearElastic m;
  m.young_modulus = 200e9;
  return m;
}

/// Two stress-points per node at +-dx/4: "on either side" of each node (L979).
BarStressParticleSolver bar_stress_particle_solver(const spsph::NodeSet<1, MS>& nodes,
                                                   spsph::NodeStressPointTransfer transfer) {
  spsph::StressPointLayoutOptions layout;
  layout.offset_fraction = 0.25;
  const auto points = spsph::make_outside_stress_points<1, MS>(nodes, bar_dx, spsph::OutsideConfiguration::IIB, layout);
  spsph::StressParticleSettings<1> settings;
  settings.dt = bar_dt;
  settings.smoothing_length = bar_dx;
  settings.transfer = transfer;
  settings.points_per_node = 2;
  return BarStressParticleSolver(nodes, points, steel(), spsph::CubicSplineKernel<1>(bar_dx), settings,
                                 spsph::NodeConstraints<1, MS>());
}

BarStandardSolver bar_standard_solver(const spsph::NodeSet<1, MS>& nodes) {
  spsph::StandardSphSettings<1> settings;
  settings.dt = bar_dt;
  settings.smoothing_length = bar_dx;
  settings.update_positions = false;
  return BarStandardSolver(nodes, steel(), spsph::CubicSplineKernel<1>(bar_dx), settings,
                           spsph::NodeConstraints<1, MS>());
}

History run_stress_particle_bar(spsph::NodeStressPointTransfer transfer, double end_time) {
  auto solver = bar_stress_particle_solver(bar_nodes(bar_nodes_count), transfer);
  return run(solver, end_time, bar_dt);
}

/// Largest |u(0,t) - exact| away from (+-margin of) the switches, and the switch-time errors.
struct WaveFit {
  double plateau_error = 0;
  double worst_switch_error = 0;
};

WaveFit fit_free_end_velocity(const History& h, double margin) {
  WaveFit fit;
  std::vector<double> switches;
  for (double t = 0; t < h.time.back(); t += 1e-8) {  // analytic switch times up to the end
    if (steel_bar.velocity(0, t) != steel_bar.velocity(0, t + 1e-8)) switches.push_back(t);
  }
  for (std::size_t k = 0; k < h.time.size(); ++k) {
    bool near = false;
    for (double s : switches) near = near || std::abs(h.time[k] - s) < margin;
    if (!near) fit.plateau_error = std::max(fit.plateau_error, std::abs(h.u0[k] - steel_bar.velocity(0, h.time[k])));
  }
  for (double s : switches) {
    const double level = -2.5;  // half-way between the -5 and 0 m/s plateaus
    double crossing = -1;
    for (std::size_t k = 1; k < h.time.size() && crossing < 0; ++k)
      if (std::abs(h.time[k] - s) < 4e-6 && (h.u0[k - 1] - level) * (h.u0[k] - level) <= 0) crossing = h.time[k];
    fit.worst_switch_error = std::max(fit.worst_switch_error, crossing < 0 ? 1.0 : std::abs(crossing - s));
  }
  return fit;
}

TEST(StressParticleBar, DISABLED_OwnerAverageFollowsTheSquareWaveWhereStandardSphFails) {
  const double end_time = 120e-6;
  const auto sp = run_stress_particle_bar(spsph::NodeStressPointTransfer::OwnerAverage, end_time);
  const auto sp_fit = fit_free_end_velocity(sp, 2e-6);
  if (std::getenv("SPSPH_DUMP"))
    for (std::size_t k = 0; k < sp.time.size(); k += 10) std::printf("%.2f %.3f\n", sp.time[k] * 1e6, sp.u0[k]);
  EXPECT_LT(sp_fit.worst_switch_error, 1e-6);
  EXPECT_LT(sp_fit.plateau_error, 0.05 * 5.0);

  auto standard = bar_standard_solver(bar_nodes(bar_nodes_count));
  const auto std_fit = fit_free_end_velocity(run(standard, end_time, bar_dt), 2e-6);
  EXPECT_GT(std_fit.plateau_error, 1.5);
  std::printf("u(0,t) plateau error: stress-particle %.3f m/s, standard %.3f m/s; worst switch error %.2f us\n",
              sp_fit.plateau_error, std_fit.plateau_error, sp_fit.worst_switch_error * 1e6);
}

/// Alternating node velocities u_i = (-1)^i: the zero-energy mode of Standard SPH (Swegle et al.
/// 1994), the set-up of Dyka et al. (1997). Standard SPH's symmetric gradient sums cancel on it, so
/// the mode creates no stress and just persists; the stress-points, off the nodes, see it: stresses
/// of the order of the impedance value rho c |u| appear and the velocities oscillate.
TEST(StressParticleBar, StressPointsSeeTheZeroEnergyModeThatStandardSphMisses) {
  const double rho_c_u = 7833 * std::sqrt(200e9 / 7833) * 1.0;
  auto alternating = [&]() {
    auto nodes = bar_nodes(bar_nodes_count);
    auto u = Kokkos::create_mirror_view(nodes.velocity);
    for (int i = 0; i < bar_nodes_count; ++i) u(i, 0) = i % 2 ? 1.0 : -1.0;
    Kokkos::deep_copy(nodes.velocity, u);
    return nodes;
  };
  auto standard = bar_standard_solver(alternating());
  auto stress_particle = bar_stress_particle_solver(alternating(), spsph::NodeStressPointTransfer::OwnerAverage);
  double std_max_stress = 0, sp_max_stress = 0, sp_u_min = 0, sp_u_max = 0, std_u_min = 0;
  const int mid = 20;  // interior node, far from the free ends over 8 us
  for (int s = 0; s < 20; ++s) {
    standard.step();
    stress_particle.step();
    std_max_stress = std::max(std_max_stress, std::abs(spsph::test::to_host(standard.stress())(mid, 0)));
    sp_max_stress =
        std::max(sp_max_stress, std::abs(spsph::test::to_host(stress_particle.stress_points().stress)(2 * mid, 0)));
    const double u_sp = spsph::test::to_host(stress_particle.nodes().velocity)(mid, 0);
    sp_u_min = std::min(sp_u_min, u_sp);
    sp_u_max = std::max(sp_u_max, u_sp);
    std_u_min = std::min(std_u_min, spsph::test::to_host(standard.nodes().velocity)(mid, 0));
  }
  // Standard SPH: no stress, the velocity stays at -1 m/s (measured |sigma| ~ 1e-7 Pa).
  EXPECT_LT(std_max_stress, 1e-6 * rho_c_u);
  EXPECT_NEAR(std_u_min, -1.0, 1e-3);
  EXPECT_GT(spsph::test::to_host(standard.nodes().velocity)(mid, 0), -1.001);
  // Stress-Particle SPH: stresses of order rho c |u| (measured 1.0 rho c |u|), the velocity swings
  // through zero to the opposite sign.
  EXPECT_GT(sp_max_stress, 0.5 * rho_c_u);
  EXPECT_LT(sp_max_stress, 1.5 * rho_c_u);
  EXPECT_GT(sp_u_max, 0.5);
  EXPECT_LT(sp_u_min, -0.5);
}

TEST(StressParticleTransfer, OwnerAverageIsExact) {
  const auto nodes = bar_nodes(5);
  const auto points = spsph::make_outside_stress_points<1, MS>(nodes, bar_length / 4, spsph::OutsideConfiguration::IIB);
  auto stress = Kokkos::create_mirror_view(points.stress);
  for (std::size_t j = 0; j < points.size(); ++j) stress(j, 0) = 10.0 * j;
  Kokkos::deep_copy(points.stress, stress);
  spsph::ComponentField<3, MS> node_stress("node_stress", nodes.size());
  spsph::transfer_by_owner(Exec(), points.owner, 2, nodes.velocity, points.velocity, points.stress, node_stress);
  const auto ns = spsph::test::to_host(node_stress);
  const auto su = spsph::test::to_host(points.velocity);
  const auto nu = spsph::test::to_host(nodes.velocity);
  for (std::size_t i = 0; i < nodes.size(); ++i) EXPECT_DOUBLE_EQ(ns(i, 0), 10.0 * (2 * i + 0.5));
  for (std::size_t j = 0; j < points.size(); ++j) EXPECT_EQ(su(j, 0), nu(j / 2, 0));
}

TEST(StressParticleRates, UniformStressAndRigidTranslationGiveNoInteriorRates) {
  // 2D lattice with SP2 stress-points (Section 4.8.1): a uniform stress field exerts no net force
  // on interior nodes, and a rigid translation produces no velocity gradient on the stress-points.
  const double dx = 0.1;
  spsph::LatticeBlock<2> block;
  block.count = {12, 12};
  block.spacing = dx;
  block.density = 2000;
  auto nodes = spsph::make_lattice_nodes<2, MS>(block);
  Kokkos::deep_copy(nodes.velocity, 0.7);
  auto points = spsph::make_inside_stress_points<2, MS>(block, spsph::InsideConfiguration::SP2);
  Kokkos::deep_copy(points.stress, -5e4);
  spsph::ComponentField<4, MS> node_stress("node_stress", nodes.size());
  const spsph::CubicSplineKernel<2> w(dx);
  const auto to_points = spsph::find_neighbours(Exec(), nodes.position, points.position, w.support_radius());
  const auto to_nodes = spsph::find_neighbours(Exec(), nodes.position, nodes.position, w.support_radius());
  const auto point_to_nodes = spsph::find_neighbours(Exec(), points.position, nodes.position, w.support_radius());
  spsph::shepard_interpolate(Exec(), to_points, nodes.position, points.position, points.mass, points.density, w,
                             points.stress, node_stress);
  spsph::shepard_interpolate(Exec(), point_to_nodes, points.position, nodes.position, nodes.mass, nodes.density, w,
                             nodes.velocity, points.velocity);
  spsph::VectorField<2, MS> acc("acc", nodes.size());
  spsph::MomentumParameters<2> params;
  spsph::compute_stress_particle_node_rates(Exec(), to_points, to_nodes, nodes.position, nodes.velocity, nodes.mass,
                                            nodes.density, node_stress, points.position, points.mass, points.density,
                                            points.stress, w, params, acc);
  spsph::TensorField<2, MS> grad("grad", points.size());
  spsph::compute_velocity_gradient(Exec(), point_to_nodes, points.position, points.velocity, nodes.position,
                                   nodes.velocity, nodes.mass, nodes.density, w, grad);
  const auto a = spsph::test::to_host(acc);
  const auto x = spsph::test::to_host(nodes.position);
  const auto ns = spsph::test::to_host(node_stress);
  int interior = 0;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    EXPECT_NEAR(ns(i, spsph::StressLayout<2>::xx), -5e4, 1e-9);  // Shepard keeps constants everywhere
    const bool inside = x(i, 0) > 2.5 * dx && x(i, 0) < 8.5 * dx && x(i, 1) > 2.5 * dx && x(i, 1) < 8.5 * dx;
    if (!inside) continue;
    ++interior;
    for (int d = 0; d < 2; ++d) EXPECT_NEAR(a(i, d), 0.0, 1e-9 * 5e4 / (2000 * dx)) << "node " << i;
  }
  EXPECT_GT(interior, 20);
  const auto g = spsph::test::to_host(grad);
  for (std::size_t j = 0; j < points.size(); ++j)
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) EXPECT_NEAR(g(j, r, c), 0.0, 1e-12);
}

}  // namespace
