// Stress-point motion (Section 6.0 (A) follow-the-node and (D) interpolated velocity, with and
// without XSPH, which moves the stress-points by the nodes' interpolated XSPH moves): a free
// block in rigid translation must translate exactly, nodes and stress-points alike, through several
// neighbour-list rebuilds, and stay stress-free; a case with small displacements gives the same
// answer with and without moving the particles.

#include "BundledCaseRun.hpp"
#include "TestCommon.hpp"

#include <spsph/core/Lattice.hpp>
#include <spsph/core/SmoothingKernel.hpp>
#include <spsph/core/StressPointLayout.hpp>
#include <spsph/core/materials/LinearElastic.hpp>
#include <spsph/kernels/StressPointMotion.hpp>
#include <spsph/solver/StressParticleSolver.hpp>

#include <array>
#include <cmath>
#include <cstdio>

namespace {

using spsph::Real;
using Exec = spsph::DefaultExecSpace;
using MS = Exec::memory_space;

constexpr double dx = 0.1, u_x = 0.3, u_y = -0.2;

spsph::LatticeBlock<2> block() {
  spsph::LatticeBlock<2> b;
  b.count = {10, 8};
  b.spacing = dx;
  b.density = 2000;
  return b;
}

using MotionSolver = spsph::StressParticleSolver<2, spsph::LinearElastic, spsph::CubicSplineKernel<2>, Exec>;

/// The block with velocity u(x, y) on its nodes and SP2 (inside) or IIB (outside) stress-points,
/// plus copies of the initial positions (to_host may alias host-space Views, which move).
struct MovingBlock {
  spsph::NodeSet<2, MS> nodes;
  spsph::StressPointSet<2, MS> points;
  spsph::VectorField<2, MS>::HostMirror x0, p0;
};

template <class Velocity>
MovingBlock moving_block(bool outside, const Velocity& u) {
  MovingBlock b;
  b.nodes = spsph::make_lattice_nodes<2, MS>(block());
  auto v = Kokkos::create_mirror_view(b.nodes.velocity);
  b.x0 = Kokkos::create_mirror(b.nodes.position);
  Kokkos::deep_copy(b.x0, b.nodes.position);
  for (std::size_t i = 0; i < b.nodes.size(); ++i) {
    const auto ui = u(b.x0(i, 0), b.x0(i, 1));
    v(i, 0) = ui[0], v(i, 1) = ui[1];
  }
  Kokkos::deep_copy(b.nodes.velocity, v);
  b.points = outside ? spsph::make_outside_stress_points<2, MS>(b.nodes, dx, spsph::OutsideConfiguration::IIB)
                     : spsph::make_inside_stress_points<2, MS>(block(), spsph::InsideConfiguration::SP2);
  b.p0 = Kokkos::create_mirror(b.points.position);
  Kokkos::deep_copy(b.p0, b.points.position);
  return b;
}

/// A soft elastic soil (E = 1 MPa), h = 1.2 dx, moving nodes.
MotionSolver moving_solver(const MovingBlock& b, spsph::StressParticleSettings<2> settings) {
  spsph::LinearElastic soil;
  soil.young_modulus = 1e6;
  soil.poisson_ratio = 0.3;
  settings.smoothing_length = 1.2 * dx;
  settings.update_positions = true;
  return MotionSolver(b.nodes, b.points, soil, spsph::CubicSplineKernel<2>(settings.smoothing_length), settings,
                      spsph::NodeConstraints<2, MS>());
}

struct Translation {
  double node_error = 0, point_error = 0, max_stress = 0;
  long builds = 0;
};

Translation translate(bool outside, spsph::StressPointMotion motion, spsph::InterpolationMethod method,
                      Real xsph_epsilon = 0) {
  const auto b = moving_block(outside, [](double, double) { return std::array<double, 2>{u_x, u_y}; });
  const auto &x0 = b.x0, &p0 = b.p0;
  spsph::StressParticleSettings<2> settings;
  settings.dt = 0.01;  // moves 0.36 dx per step: a rebuild every few steps (skin 0.1 x 2.4 dx)
  settings.point_motion = motion;
  settings.interpolation = method;
  settings.xsph_epsilon = xsph_epsilon;
  settings.cspm_velocity_gradient = settings.cspm_divergence = true;
  auto solver = moving_solver(b, settings);
  for (int s = 0; s < 40; ++s) solver.step();
  const double t = solver.time();
  Translation r;
  const auto x = spsph::test::to_host(solver.nodes().position);
  const auto p = spsph::test::to_host(solver.stress_points().position);
  const auto sigma = spsph::test::to_host(solver.stress_points().stress);
  for (std::size_t i = 0; i < x.extent(0); ++i)
    r.node_error =
        std::max({r.node_error, std::abs(x(i, 0) - x0(i, 0) - u_x * t), std::abs(x(i, 1) - x0(i, 1) - u_y * t)});
  for (std::size_t j = 0; j < p.extent(0); ++j) {
    r.point_error =
        std::max({r.point_error, std::abs(p(j, 0) - p0(j, 0) - u_x * t), std::abs(p(j, 1) - p0(j, 1) - u_y * t)});
    for (int c = 0; c < 4; ++c) r.max_stress = std::max(r.max_stress, std::abs(sigma(j, c)));
  }
  r.builds = solver.neighbour_list_builds();
  return r;
}

TEST(StressParticleMotion, FollowTheNodeTranslatesRigidly) {
  const auto r = translate(true, spsph::StressPointMotion::FollowNode, spsph::InterpolationMethod::Shepard);
  EXPECT_LT(r.node_error, 1e-12);
  EXPECT_LT(r.point_error, 1e-12);
  EXPECT_LT(r.max_stress, 1e-6);  // Pa, against E = 1 MPa: no spurious strain from the motion
  EXPECT_GT(r.builds, 5);         // the lists were rebuilt on the way (moved 4.8 support radii)
}

TEST(StressParticleMotion, InterpolatedVelocityTranslatesRigidlyForEveryInterpolation) {
  for (const auto method :
       {spsph::InterpolationMethod::Shepard, spsph::InterpolationMethod::Average, spsph::InterpolationMethod::Mls})
    for (const bool outside : {false, true}) {
      const auto r = translate(outside, spsph::StressPointMotion::InterpolatedVelocity, method);
      // Round-off: MLS's moment-matrix solves leave ~1e-11 m and ~5e-5 Pa (3e-11 of E u t / dx).
      EXPECT_LT(r.node_error, 1e-10) << spsph::to_string(method);
      EXPECT_LT(r.point_error, 1e-10) << spsph::to_string(method);
      EXPECT_LT(r.max_stress, 1e-3) << spsph::to_string(method);
      EXPECT_GT(r.builds, 5);
    }
}

// XSPH leaves a uniform velocity alone, so with it the block still translates rigidly, nodes and
// stress-points (which then move by the nodes' interpolated XSPH moves) alike.
TEST(StressParticleMotion, InterpolatedVelocityWithXsphTranslatesRigidly) {
  for (const bool outside : {false, true}) {
    const auto r =
        translate(outside, spsph::StressPointMotion::InterpolatedVelocity, spsph::InterpolationMethod::Shepard, 0.5);
    EXPECT_LT(r.node_error, 1e-12);
    EXPECT_LT(r.point_error, 1e-12);
    EXPECT_LT(r.max_stress, 1e-6);
    EXPECT_GT(r.builds, 5);
  }
}

struct XsphStep {
  double oracle_error = 0;  // |dx_sp - sum_j phi_sj dx_j|, max over the stress-points [m]
  double largest_move = 0;  // max |dx_sp| [m]
};

// One step of a block with a non-uniform velocity field. Oracle (brute force, on the host): the
// nodes' actual moves dx_j = x_j^1 - x_j^0, interpolated to each stress-point with the Shepard
// weights phi_sj = V_j W_sj / sum_k V_k W_sk of the geometry before the step.
XsphStep xsph_step(bool outside, bool point_xsph) {
  const auto b = moving_block(outside, [](double x, double y) {
    return std::array<double, 2>{0.2 * std::sin(3.0 * y) + 0.05 * std::cos(7.0 * x),
                                 0.1 * std::cos(2.0 * x) * std::sin(5.0 * y)};
  });
  const auto &x0 = b.x0, &p0 = b.p0;
  spsph::StressParticleSettings<2> settings;
  settings.dt = 2e-3;
  settings.point_motion = spsph::StressPointMotion::InterpolatedVelocity;
  settings.xsph_epsilon = 0.5;
  settings.point_xsph = point_xsph;
  auto solver = moving_solver(b, settings);
  const spsph::CubicSplineKernel<2> kernel(1.2 * dx);
  solver.step();
  const auto x1 = spsph::test::to_host(solver.nodes().position);
  const auto p1 = spsph::test::to_host(solver.stress_points().position);
  const auto mass = spsph::test::to_host(solver.nodes().mass);
  const auto rho = spsph::test::to_host(solver.nodes().density);
  XsphStep r;
  for (std::size_t s = 0; s < p0.extent(0); ++s) {
    double sum_w = 0, move[2] = {0, 0};
    for (std::size_t j = 0; j < x0.extent(0); ++j) {
      const double w = mass(j) / rho(j) * kernel.value(std::hypot(p0(s, 0) - x0(j, 0), p0(s, 1) - x0(j, 1)));
      sum_w += w;
      for (int d = 0; d < 2; ++d) move[d] += w * (x1(j, d) - x0(j, d));
    }
    for (int d = 0; d < 2; ++d) {
      EXPECT_TRUE(std::isfinite(p1(s, d))) << "stress-point " << s;  // std::max would drop a NaN
      r.oracle_error = std::max(r.oracle_error, std::abs(p1(s, d) - p0(s, d) - move[d] / sum_w));
      r.largest_move = std::max(r.largest_move, std::abs(p1(s, d) - p0(s, d)));
    }
  }
  return r;
}

TEST(StressParticleMotion, XsphStressPointsMoveWithTheInterpolatedNodeMoves) {
  for (const bool outside : {false, true}) {
    const auto with = xsph_step(outside, true);
    // About 0.2 m/s x 2 ms (|u| <= 0.25 m/s, so at most ~5e-4 m; measured 4.66e-4 m SP2, 4.79e-4 m IIB).
    EXPECT_GT(with.largest_move, 1e-4);
    EXPECT_LT(with.largest_move, 1e-3);
    EXPECT_LT(with.oracle_error, 1e-12 * with.largest_move) << (outside ? "IIB" : "SP2");
    // Without it the stress-points keep Eq. (4.113) with their own velocity, which misses the
    // nodes' XSPH correction: the oracle must be able to tell the two apart.
    const auto without = xsph_step(outside, false);
    // Measured 1.4e-5 m (SP2) and 1.6e-5 m (IIB), 3.0 % and 3.3 % of the largest move: the size of
    // the missed XSPH correction; one of the order of the move itself would be a wrong move.
    EXPECT_GT(without.oracle_error, 1e-3 * without.largest_move) << (outside ? "IIB" : "SP2");
    EXPECT_LT(without.oracle_error, 0.1 * without.largest_move) << (outside ? "IIB" : "SP2");
    std::printf("%s: largest stress-point move %.3e m; from the oracle %.1e m with XSPH, %.1e m without\n",
                outside ? "IIB" : "SP2", with.largest_move, with.oracle_error, without.oracle_error);
  }
}

TEST(StressParticleMotion, FixedNodesNeedFixedStressPointsAndViceVersa) {
  auto nodes = spsph::make_lattice_nodes<2, MS>(block());
  auto points = spsph::make_inside_stress_points<2, MS>(block(), spsph::InsideConfiguration::SP2);
  spsph::StressParticleSettings<2> settings;
  settings.dt = 1e-3;
  settings.smoothing_length = dx;
  settings.update_positions = true;  // but point_motion stays Fixed
  using Solver = spsph::StressParticleSolver<2, spsph::LinearElastic, spsph::CubicSplineKernel<2>, Exec>;
  EXPECT_THROW(Solver(nodes, points, spsph::LinearElastic(), spsph::CubicSplineKernel<2>(dx), settings,
                      spsph::NodeConstraints<2, MS>()),
               std::invalid_argument);
  settings.point_motion = spsph::StressPointMotion::FollowNode;  // inside stress-points have no owner
  EXPECT_THROW(Solver(nodes, points, spsph::LinearElastic(), spsph::CubicSplineKernel<2>(dx), settings,
                      spsph::NodeConstraints<2, MS>()),
               std::invalid_argument);
}

// The elastic slope moves about 1 cm on 10 m: moving the particles changes the answer by far less
// than the discretisation error (measured: sigma_yy at (0, 5) -100.56 vs -100.63 kPa, top settlement
// 1.0332 vs 1.0347 cm).
TEST(StressParticleMotion, ElasticSlopeWithMovingParticlesMatchesTheFixedRun) {
  const auto fixed = spsph::test::run_bundled("slope_elastic_sp", {}, "slope_motion_fixed");
  const auto moving =
      spsph::test::run_bundled("slope_elastic_sp", {"method.update_positions=true"}, "slope_motion_moving");
  for (const char* probe : {"syy_x0_y2p5", "syy_x0_y5", "syy_x0_y7p5"})
    EXPECT_NEAR(moving.probes[probe].back(), fixed.probes[probe].back(), 0.005 * std::abs(fixed.probes[probe].back()))
        << probe;
  EXPECT_NEAR(moving.probes["disp_x0_y10"].back(), fixed.probes["disp_x0_y10"].back(), 0.01 * 0.0103);
}

// Inside approach, Section 5.5.1 (Figure 5.20): a node that interacts with no stress-point is held
// at zero velocity (and, with the option off, keeps drifting: nothing else acts on it without
// gravity).
double isolated_node_speed_after_a_step(bool zero_isolated) {
  auto main_block = block();
  spsph::LatticeBlock<2> lone;
  lone.count = {1, 1};
  lone.spacing = dx;
  lone.density = 2000;
  lone.origin = {5.0, 5.0};  // far outside the block's support
  spsph::NodeSet<2, Kokkos::HostSpace> host(main_block.size() + 1);
  spsph::fill_lattice_block(host, 0, main_block);
  spsph::fill_lattice_block(host, main_block.size(), lone);
  host.velocity(main_block.size(), 0) = 1.0;
  auto nodes = spsph::copy_nodes_to<MS>(host);
  auto points = spsph::make_inside_stress_points<2, MS>(main_block, spsph::InsideConfiguration::SP2);
  spsph::StressParticleSettings<2> settings;
  settings.dt = 1e-4;
  settings.smoothing_length = 1.2 * dx;
  settings.update_positions = true;
  settings.point_motion = spsph::StressPointMotion::InterpolatedVelocity;
  settings.zero_isolated_node_velocity = zero_isolated;
  spsph::LinearElastic soil;
  soil.young_modulus = 1e6;
  soil.poisson_ratio = 0.3;
  spsph::StressParticleSolver<2, spsph::LinearElastic, spsph::CubicSplineKernel<2>, Exec> solver(
      nodes, points, soil, spsph::CubicSplineKernel<2>(settings.smoothing_length), settings,
      spsph::NodeConstraints<2, MS>());
  EXPECT_EQ(solver.isolated_nodes(), zero_isolated ? 1 : 0);
  solver.step();
  return std::abs(spsph::test::to_host(solver.nodes().velocity)(main_block.size(), 0));
}

TEST(StressParticleMotion, NodesWithoutStressPointsAreHeldAtZeroVelocity) {
  EXPECT_EQ(isolated_node_speed_after_a_step(true), 0.0);
  EXPECT_DOUBLE_EQ(isolated_node_speed_after_a_step(false), 1.0);
}

// Velocity-vector approach (Section 6.4.2, Eqs. (6.2)-(6.5)), r = dx/3: a block moving at 30
// degrees puts each node's pair at +-(r cos 30, r sin 30) = +-(0.289, 0.167) dx; the y component is
// below dx/5, so the staggering fix grows it by dx/3 to 0.5 dx. With a filter that has not yet run
// (n_t > steps taken) every node is frozen at its initial IIB offsets +-(dx/3, dx/3).
std::vector<double> velocity_vector_offsets(int filter_steps) {
  auto nodes = spsph::make_lattice_nodes<2, MS>(block());
  const double angle = M_PI / 6, speed = 0.5;
  auto v = Kokkos::create_mirror_view(nodes.velocity);
  for (std::size_t i = 0; i < nodes.size(); ++i) v(i, 0) = speed * std::cos(angle), v(i, 1) = speed * std::sin(angle);
  Kokkos::deep_copy(nodes.velocity, v);
  auto points = spsph::make_outside_stress_points<2, MS>(nodes, dx, spsph::OutsideConfiguration::IIB);
  spsph::StressParticleSettings<2> settings;
  settings.smoothing_length = 1.2 * dx;
  settings.dt = 0.04;  // 0.2 dx per step, more than the filter's 0.125 dx
  settings.update_positions = true;
  settings.point_motion = spsph::StressPointMotion::VelocityVector;
  settings.velocity_vector_radius = dx / 3;
  settings.lattice_spacing = dx;
  settings.motion_filter_distance = 0.125 * dx;
  settings.motion_filter_steps = filter_steps;
  spsph::LinearElastic soil;
  soil.young_modulus = 1e6;
  soil.poisson_ratio = 0.3;
  spsph::StressParticleSolver<2, spsph::LinearElastic, spsph::CubicSplineKernel<2>, Exec> solver(
      nodes, points, soil, spsph::CubicSplineKernel<2>(settings.smoothing_length), settings,
      spsph::NodeConstraints<2, MS>());
  for (int s = 0; s < 3; ++s) solver.step();
  const auto x = spsph::test::to_host(solver.nodes().position);
  const auto p = spsph::test::to_host(solver.stress_points().position);
  const auto sigma = spsph::test::to_host(solver.stress_points().stress);
  double max_stress = 0;
  for (std::size_t j = 0; j < p.extent(0); ++j)
    for (int c = 0; c < 4; ++c) max_stress = std::max(max_stress, std::abs(sigma(j, c)));
  EXPECT_LT(max_stress, 1e-3);  // Pa, E = 1 MPa: a rigid translation (measured ~1e-5, round-off)
  // Offsets of the first node's pair, in units of dx; every node must agree with it.
  std::vector<double> out = {(p(0, 0) - x(0, 0)) / dx, (p(0, 1) - x(0, 1)) / dx, (p(1, 0) - x(0, 0)) / dx,
                             (p(1, 1) - x(0, 1)) / dx};
  for (std::size_t i = 0; i < x.extent(0); ++i)
    for (int k = 0; k < 2; ++k)
      for (int d = 0; d < 2; ++d) EXPECT_NEAR((p(2 * i + k, d) - x(i, d)) / dx, out[2 * k + d], 1e-9) << "node " << i;
  return out;
}

TEST(StressParticleMotion, VelocityVectorAlignsThePairWithTheVelocityAndStaggersIt) {
  const auto aligned = velocity_vector_offsets(1);
  const double rx = std::cos(M_PI / 6) / 3, ry = std::sin(M_PI / 6) / 3 + 1.0 / 3;  // 0.2887, 0.5
  EXPECT_NEAR(aligned[0], rx, 1e-9);
  EXPECT_NEAR(aligned[1], ry, 1e-9);
  EXPECT_NEAR(aligned[2], -rx, 1e-9);
  EXPECT_NEAR(aligned[3], -ry, 1e-9);
  const auto frozen = velocity_vector_offsets(1000);  // the filter has not run: initial IIB offsets
  EXPECT_NEAR(frozen[0], 1.0 / 3, 1e-9);
  EXPECT_NEAR(frozen[1], 1.0 / 3, 1e-9);
  EXPECT_NEAR(frozen[2], -1.0 / 3, 1e-9);
  EXPECT_NEAR(frozen[3], -1.0 / 3, 1e-9);
}

// Concentration criterion (Section 6.4.1, Eq. (6.1)): in place, every node keeps its initial
// concentration and nothing is reset; with the stress-points carried away (here: all shifted by
// 10 dx), every node's concentration drops to zero and each stress-point returns to its node's
// position plus its initial offset.
TEST(StressParticleMotion, ConcentrationCriterionResetsDiluteStressPoints) {
  const auto nodes = spsph::make_lattice_nodes<2, MS>(block());
  auto points = spsph::make_outside_stress_points<2, MS>(nodes, dx, spsph::OutsideConfiguration::IIB);
  const spsph::CubicSplineKernel<2> w(1.2 * dx);
  const std::size_t n = nodes.size(), m = points.size();
  spsph::VectorField<2, MS> offset("offset", m);
  spsph::stress_point_offsets(Exec(), points.position, nodes.position, points.owner, offset);
  spsph::ScalarField<MS> c0("c0", n), c("c", n);
  auto list = spsph::find_neighbours(Exec(), nodes.position, points.position, w.support_radius());
  spsph::stress_point_concentration(Exec(), list, nodes.position, points.position, points.mass, points.density, w, c0);
  const auto c0h = spsph::test::to_host(c0);
  for (std::size_t i = 0; i < n; ++i) EXPECT_GT(c0h(i), 0.2) << i;  // interior ~1, edges ~0.5, corners ~0.25
  EXPECT_EQ(
      spsph::reset_dilute_stress_points(Exec(), c0, c0, 0.8, points.owner, nodes.position, offset, points.position), 0);
  auto shifted = Kokkos::create_mirror(points.position);
  Kokkos::deep_copy(shifted, points.position);
  for (std::size_t j = 0; j < m; ++j) shifted(j, 0) += 10 * dx;
  Kokkos::deep_copy(points.position, shifted);
  list = spsph::find_neighbours(Exec(), nodes.position, points.position, w.support_radius());
  spsph::stress_point_concentration(Exec(), list, nodes.position, points.position, points.mass, points.density, w, c);
  EXPECT_EQ(
      spsph::reset_dilute_stress_points(Exec(), c, c0, 0.8, points.owner, nodes.position, offset, points.position),
      static_cast<int>(m));
  const auto p = spsph::test::to_host(points.position);
  const auto x = spsph::test::to_host(nodes.position);
  const auto d = spsph::test::to_host(offset);
  for (std::size_t j = 0; j < m; ++j)
    for (int k = 0; k < 2; ++k) EXPECT_NEAR(p(j, k), x(j / 2, k) + d(j, k), 1e-12);
}

}  // namespace
