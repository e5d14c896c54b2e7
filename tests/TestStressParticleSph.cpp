// Stress-Particle SPH (positions fixed): the node <-> stress-point transfers and the node rates on
// simple fields, and the zero-energy mode of the 1D bar of Section 5.2 (Dyka et al. set-up: 41
// nodes, 82 stress-points, h = dx, dt = 0.4 us, no AV). The bar's shock case is a bundled case
// (cases/bar1d_dyka1995_sp.toml, TestBundledCases); its dispersion is in TestBarDispersion.

#include "BarAnalytic.hpp"
#include "TestCommon.hpp"
#include "reference/StressParticleReferenceRates.hpp"
#include "reference/UnfusedVelocityGradient.hpp"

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

spsph::NodeSet<1, MS> bar_nodes(int n) { return spsph::test::dyka_bar_nodes<MS>(n); }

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

/// Two stress-points per node at +-dx/4: "on either side" of each node (Section 4.1, Figure 4.1a).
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
    const double s_sp = spsph::test::to_host(stress_particle.stress_points().stress)(2 * mid, 0);
    const double u_sp = spsph::test::to_host(stress_particle.nodes().velocity)(mid, 0);
    // std::max / std::min drop a NaN: check the samples themselves.
    EXPECT_TRUE(std::isfinite(s_sp) && std::isfinite(u_sp)) << "step " << s;
    sp_max_stress = std::max(sp_max_stress, std::abs(s_sp));
    sp_u_min = std::min(sp_u_min, u_sp);
    sp_u_max = std::max(sp_u_max, u_sp);
    std_u_min = std::min(std_u_min, spsph::test::to_host(standard.nodes().velocity)(mid, 0));
  }
  // Standard SPH: no stress, the velocity stays at -1 m/s (measured |sigma| ~ 1e-7 Pa).
  EXPECT_LT(std_max_stress, 1e-6 * rho_c_u);
  EXPECT_NEAR(std_u_min, -1.0, 1e-3);
  EXPECT_GT(spsph::test::to_host(standard.nodes().velocity)(mid, 0), -1.001);
  // Stress-Particle SPH: stresses of order rho c |u| (measured 1.0 rho c |u|), the velocity swings
  // through zero to the opposite sign (measured -0.996 to 0.999 m/s), but not beyond the initial
  // 1 m/s (bound: 10 % margin): nothing feeds the mode energy.
  EXPECT_GT(sp_max_stress, 0.5 * rho_c_u);
  EXPECT_LT(sp_max_stress, 1.5 * rho_c_u);
  EXPECT_GT(sp_u_max, 0.5);
  EXPECT_LT(sp_u_min, -0.5);
  EXPECT_LT(sp_u_max, 1.1);
  EXPECT_GT(sp_u_min, -1.1);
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
