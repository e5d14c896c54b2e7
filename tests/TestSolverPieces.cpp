// The solver's building blocks on their own: the RK4 stage arithmetic, the Jaumann term, the CSPM
// correction, the artificial viscosity's sign, continuity density and the XSPH position update.

#include "TestCommon.hpp"
#include "reference/UnfusedMomentumRate.hpp"
#include "reference/UnfusedVelocityGradient.hpp"

#include <spsph/core/JaumannRate.hpp>
#include <spsph/core/Lattice.hpp>
#include <spsph/core/SmoothingKernel.hpp>
#include <spsph/core/materials/LinearElastic.hpp>
#include <spsph/kernels/CspmCorrection.hpp>
#include <spsph/kernels/MomentumRate.hpp>
#include <spsph/kernels/NodeConstraints.hpp>
#include <spsph/kernels/PairKernelCache.hpp>
#include <spsph/kernels/PositionUpdate.hpp>
#include <spsph/kernels/VelocityGradient.hpp>
#include <spsph/solver/Rk4.hpp>
#include <spsph/solver/StandardSphSolver.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace {

using spsph::Real;
using Exec = spsph::DefaultExecSpace;
using MS = Exec::memory_space;

TEST(Rk4, OneStepOfLinearDecayIsTheFourthOrderPolynomial) {
  // phi' = lambda phi: one classic RK4 step multiplies phi by 1 + z + z^2/2 + z^3/6 + z^4/24.
  const Real lambda = -3.0, dt = 0.1, z = lambda * dt;
  spsph::ScalarField<MS> phi("phi", 1), k("k", 1), acc("acc", 1), stage("stage", 1);
  Kokkos::deep_copy(phi, 2.0);
  Kokkos::deep_copy(stage, 2.0);
  for (int s = 0; s < 4; ++s) {
    auto stage_h = spsph::test::to_host(stage);
    auto k_h = Kokkos::create_mirror_view(k);
    k_h(0) = lambda * stage_h(0);
    Kokkos::deep_copy(k, k_h);
    const bool last = s == 3;
    spsph::rk4::accumulate_stage(Exec(), phi, k, acc, stage, spsph::rk4::weight[s] * dt,
                                 last ? 0.0 : spsph::rk4::stage_time[s + 1] * dt, s == 0, last);
  }
  const Real expected = 2.0 * (1 + z + z * z / 2 + z * z * z / 6 + z * z * z * z / 24);
  EXPECT_NEAR(spsph::test::to_host(phi)(0), expected, 1e-15);
}

TEST(JaumannRate, MatchesEquation439InPlaneStrain) {
  spsph::SymTensor s;
  s.xx = 3, s.yy = -1, s.xy = 2, s.zz = 0.5;
  const Real grad[2][2] = {{0.1, 0.7}, {-0.3, 0.2}};                // du_a/dx_b
  const Real w_xy = 0.5 * (grad[0][1] - grad[1][0]), w_yx = -w_xy;  // Eq. (4.40)
  const auto r = spsph::jaumann_rate<2>(s, grad);
  EXPECT_DOUBLE_EQ(r.xx, 2 * s.xy * w_xy);
  EXPECT_DOUBLE_EQ(r.yy, 2 * s.xy * w_yx);
  EXPECT_DOUBLE_EQ(r.xy, s.xx * w_yx + s.yy * w_xy);
  EXPECT_EQ(r.zz, 0.0);
  // A pure rotation rotates the stress without changing its invariants.
  const Real spin[2][2] = {{0, 1.0}, {-1.0, 0}};
  const auto q = spsph::jaumann_rate<2>(s, spin);
  EXPECT_NEAR(q.trace(), 0.0, 1e-15);
  EXPECT_NEAR(s.contract(q), 0.0, 1e-14);  // d(s:s)/dt = 2 s : s_dot = 0
}

spsph::NodeSet<2, MS> block_2d(int n, Real dx, Real jitter) {
  spsph::LatticeBlock<2> b;
  b.count = {n, n};
  b.spacing = dx;
  b.density = 2000;
  auto nodes = spsph::make_lattice_nodes<2, MS>(b);
  if (jitter > 0) spsph::jitter_positions(nodes.position, jitter * dx, 5);
  return nodes;
}

TEST(CspmCorrection, MakesLinearVelocityGradientsExactEverywhere) {
  auto nodes = block_2d(12, 0.1, 0.15);
  const spsph::CubicSplineKernel<2> w(0.12);
  const Real A[2][2] = {{0.3, -0.2}, {0.5, 0.1}};
  {
    auto x = spsph::test::to_host(nodes.position);
    auto u = Kokkos::create_mirror_view(nodes.velocity);
    for (std::size_t i = 0; i < nodes.size(); ++i)
      for (int a = 0; a < 2; ++a) u(i, a) = 1.0 + A[a][0] * x(i, 0) + A[a][1] * x(i, 1);
    Kokkos::deep_copy(nodes.velocity, u);
  }
  const auto list = spsph::find_neighbours(Exec(), nodes.position, nodes.position, w.support_radius());
  spsph::TensorField<2, MS> correction("M", nodes.size()), raw("raw", nodes.size()), corrected("c", nodes.size());
  spsph::compute_cspm_correction(Exec(), list, nodes.position, nodes.position, nodes.mass, nodes.density, w,
                                 correction);
  spsph::compute_velocity_gradient(Exec(), list, nodes.position, nodes.velocity, nodes.position, nodes.velocity,
                                   nodes.mass, nodes.density, w, raw);
  spsph::compute_velocity_gradient(Exec(), list, nodes.position, nodes.velocity, nodes.position, nodes.velocity,
                                   nodes.mass, nodes.density, w, corrected, correction);
  const auto r = spsph::test::to_host(raw), c = spsph::test::to_host(corrected);
  double raw_error = 0;
  for (std::size_t i = 0; i < nodes.size(); ++i)
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) {
        EXPECT_NEAR(c(i, a, b), A[a][b], 1e-12) << "node " << i;  // corners and edges included
        EXPECT_TRUE(std::isfinite(r(i, a, b))) << "node " << i;   // std::max would drop a NaN
        raw_error = std::max(raw_error, std::abs(r(i, a, b) - A[a][b]));
      }
  // Uncorrected: the truncated support at the boundary; measured 0.379 (|A| entries <= 0.5).
  EXPECT_GT(raw_error, 0.05);
  EXPECT_LT(raw_error, 1.0);
}

TEST(ArtificialViscosity, MatchesEquations471To473) {
  // Eqs. (4.71)-(4.73) as printed: phi = h u.x / (r^2 + 0.01 h^2), rho_bar = (rho_i + rho_j) / 2,
  // Pi = (-alpha c phi + beta phi^2) / rho_bar; over a range of approach speeds, distances and
  // densities (the one-division form must agree within round-off).
  const double h = 0.048, c = 600, alpha = 0.1, beta = 0.1;
  for (double u_dot_x : {-1e-9, -3e-4, -0.02, -1.5, -40.0})
    for (double r : {0.0, 0.01, 0.04, 0.096})
      for (double rho_j : {1000.0, 1850.0, 2650.0}) {
        const double rho_i = 1850, r2 = r * r;
        const double phi = h * u_dot_x / (r2 + 0.01 * h * h);
        const double expected = (-alpha * c * phi + beta * phi * phi) / (0.5 * (rho_i + rho_j));
        const double pi = spsph::artificial_viscosity(u_dot_x, r2, h, c, rho_i, rho_j, alpha, beta);
        EXPECT_NEAR(pi, expected, 1e-14 * std::abs(expected)) << "u.x " << u_dot_x << ", r " << r;
        EXPECT_GT(pi, 0.0);
      }
}

TEST(ArtificialViscosity, BranchFreeFormIsBitwiseTheEarlyReturn) {
  // artificial_viscosity has no branch on the sign of u.x, only on u.x = 0 (bench/README, "The
  // viscosity's branch"). It must give bitwise what the printed form with an early return gives:
  // the same value for approaching pairs, and +0 (not -0) for receding ones, u.x = -0 and u.x = 0.
  const double h = 0.048, c = 600, alpha = 0.1, beta = 0.1, rho_i = 1850;
  const auto early_return = [&](double u_dot_x, double r2, double rho_j) {
    if (u_dot_x >= 0) return 0.0;
    const double phi = h * u_dot_x / (r2 + 0.01 * h * h);
    return (-alpha * c * phi + beta * phi * phi) / (0.5 * (rho_i + rho_j));
  };
  for (double u_dot_x : {-40.0, -1.5, -0.02, -3e-4, -1e-9, -1e-300, -0.0, 0.0, 1e-300, 1e-9, 0.02, 40.0})
    for (double r2 : {0.0, 1e-4, 0.0016, 0.009216})
      for (double rho_j : {1000.0, 1850.0, 2650.0}) {
        const double expected = early_return(u_dot_x, r2, rho_j);
        const double pi = spsph::artificial_viscosity(u_dot_x, r2, h, c, rho_i, rho_j, alpha, beta);
        EXPECT_EQ(pi, expected) << "u.x " << u_dot_x << ", r^2 " << r2;
        EXPECT_EQ(std::signbit(pi), std::signbit(expected)) << "u.x " << u_dot_x << ", r^2 " << r2;
      }
}

TEST(ArtificialViscosity, OnlyActsOnApproachingPairsAndDissipates) {
  // Pi_ij >= 0 for approaching pairs, 0 when separating (Eq. (4.71)).
  EXPECT_GT(spsph::artificial_viscosity(-1.0, 0.01, 0.1, 100, 2000, 2000, 1, 1), 0.0);
  EXPECT_EQ(spsph::artificial_viscosity(+1.0, 0.01, 0.1, 100, 2000, 2000, 1, 1), 0.0);
  // Two approaching nodes, no stress: the viscous force decelerates both (kinetic energy drops).
  spsph::NodeSet<1, MS> nodes(2);
  auto x = Kokkos::create_mirror_view(nodes.position);
  auto u = Kokkos::create_mirror_view(nodes.velocity);
  x(0, 0) = 0.0, x(1, 0) = 0.1, u(0, 0) = 1.0, u(1, 0) = -1.0;
  Kokkos::deep_copy(nodes.position, x);
  Kokkos::deep_copy(nodes.velocity, u);
  Kokkos::deep_copy(nodes.mass, 1.0);
  Kokkos::deep_copy(nodes.density, 1000.0);
  const spsph::CubicSplineKernel<1> w(0.1);
  const auto list = spsph::find_neighbours(Exec(), nodes.position, nodes.position, w.support_radius());
  spsph::ComponentField<3, MS> stress("stress", 2);
  spsph::VectorField<1, MS> acc("acc", 2);
  spsph::MomentumParameters<1> params;
  params.av_alpha = 1;
  params.av_beta = 1;
  params.sound_speed = 10;
  params.smoothing_length = 0.1;
  spsph::compute_momentum_rate(Exec(), list, nodes.position, nodes.velocity, nodes.mass, nodes.density, stress, w,
                               params, spsph::TensorField<1, MS>(), acc);
  const auto a = spsph::test::to_host(acc);
  EXPECT_LT(a(0, 0), 0.0);  // node 0 moves right: pushed left
  EXPECT_GT(a(1, 0), 0.0);
  EXPECT_NEAR(a(0, 0), -a(1, 0), 1e-12);                  // equal and opposite
  EXPECT_LT(u(0, 0) * a(0, 0) + u(1, 0) * a(1, 0), 0.0);  // dE_kin/dt < 0
}

TEST(PositionUpdate, XsphMovesWithTheSmoothedVelocityAndDisplacementAccumulates) {
  auto nodes = block_2d(6, 0.1, 0.0);
  auto u = Kokkos::create_mirror_view(nodes.velocity);
  for (std::size_t i = 0; i < nodes.size(); ++i) u(i, 0) = (i == 14 ? 1.0 : 0.0), u(i, 1) = 0;
  Kokkos::deep_copy(nodes.velocity, u);
  const spsph::CubicSplineKernel<2> w(0.12);
  const auto list = spsph::find_neighbours(Exec(), nodes.position, nodes.position, w.support_radius());
  auto x0 = Kokkos::create_mirror(Kokkos::HostSpace(), nodes.position);  // a copy, not an alias
  Kokkos::deep_copy(x0, nodes.position);
  spsph::VectorField<2, MS> disp("disp", nodes.size()), scratch("scratch", nodes.size());
  const Real dt = 0.01, eps = 0.5;
  spsph::ParticleVolumes<MS> volumes;
  spsph::update_positions(Exec(), list, Kokkos::View<Real*, MS>(), nodes.position, nodes.velocity, nodes.velocity,
                          nodes.mass, nodes.density, w, dt, eps, true, disp, scratch, volumes);
  const auto x1 = spsph::test::to_host(nodes.position);
  const auto d = spsph::test::to_host(disp);
  // The moving node is slowed by its resting neighbours: (1 - eps sum_j V_j W_ij) instead of 1.
  const Real moved = x1(14, 0) - x0(14, 0);
  EXPECT_LT(moved, dt * 1.0);
  EXPECT_GT(moved, dt * 0.3);
  // Its neighbours are dragged along; displacement equals the position change.
  EXPECT_GT(x1(15, 0) - x0(15, 0), 0.0);
  for (std::size_t i = 0; i < nodes.size(); ++i) EXPECT_NEAR(d(i, 0), x1(i, 0) - x0(i, 0), 1e-15);
}

TEST(PositionUpdate, XsphWithCachedKernelValuesIsBitwiseTheEvaluatedOne) {
  // Jittered nodes with differing densities and velocities; the list carries a skin, so some pairs
  // lie beyond the support (W = 0). The cached W_ij (PairKernelCache with values) must give the
  // same bits as evaluating the kernel in the update.
  auto nodes = block_2d(8, 0.1, 0.0);
  {
    spsph::test::Random rng(3);
    auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), nodes.position);
    auto u = Kokkos::create_mirror_view(nodes.velocity);
    auto rho = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), nodes.density);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      for (int d = 0; d < 2; ++d) x(i, d) += 0.02 * (2 * rng.uniform() - 1), u(i, d) = 2 * rng.uniform() - 1;
      rho(i) *= 1 + 0.1 * rng.uniform();
    }
    Kokkos::deep_copy(nodes.position, x);
    Kokkos::deep_copy(nodes.velocity, u);
    Kokkos::deep_copy(nodes.density, rho);
  }
  const spsph::CubicSplineKernel<2> w(0.12);
  const auto list = spsph::find_neighbours(Exec(), nodes.position, nodes.position, 1.1 * w.support_radius());
  spsph::PairKernelCache<2, MS> cache;
  spsph::update_pair_kernel_cache(Exec(), list, nodes.position, nodes.position, w, cache, true);
  ASSERT_GE(cache.w.extent(0), list.num_pairs());
  const auto values = spsph::test::to_host(cache.w);
  std::size_t beyond = 0;
  for (std::size_t k = 0; k < list.num_pairs(); ++k) beyond += values(k) == 0 ? 1 : 0;
  EXPECT_GT(beyond, 0u) << "no pair beyond the support";
  std::vector<std::vector<Real>> moves;
  for (const bool cached : {false, true}) {
    spsph::VectorField<2, MS> position("x", nodes.size()), disp("disp", nodes.size()), scratch("s", nodes.size());
    Kokkos::deep_copy(position, nodes.position);
    spsph::ParticleVolumes<MS> volumes;
    spsph::update_positions(Exec(), list, cached ? cache.w : Kokkos::View<Real*, MS>(), position, nodes.velocity,
                            nodes.velocity, nodes.mass, nodes.density, w, 0.01, 0.5, true, disp, scratch, volumes);
    const auto d = spsph::test::to_host(disp);
    moves.emplace_back();
    for (std::size_t i = 0; i < nodes.size(); ++i) moves.back().push_back(d(i, 0)), moves.back().push_back(d(i, 1));
  }
  ASSERT_EQ(moves[0].size(), moves[1].size());
  EXPECT_EQ(std::memcmp(moves[0].data(), moves[1].data(), moves[0].size() * sizeof(Real)), 0);
  // Not vacuous: XSPH moved the nodes differently from their own velocities.
  const auto u = spsph::test::to_host(nodes.velocity);
  Real largest = 0;
  for (std::size_t i = 0; i < nodes.size(); ++i)
    largest = std::max(largest, std::abs(moves[0][2 * i] - 0.01 * u(i, 0)));
  EXPECT_GT(largest, 1e-4);
  // Without values the cache keeps none, so a stale W can never be read.
  spsph::update_pair_kernel_cache(Exec(), list, nodes.position, nodes.position, w, cache);
  EXPECT_EQ(cache.w.extent(0), 0u);
}

TEST(StandardSphSolver, ContinuityDensityFollowsUniformExpansion) {
  // u = e (x, y): div u = 2 e, so rho_dot = -2 e rho (Eq. (4.29)); CSPM makes the gradient exact.
  // Discretely rho_dot_i = -rho_i sum_j (m_j / rho_j) (u_j - u_i) . grad W_ij: with a uniform density
  // rho_i / rho_j = 1, so the rate stays -2 e rho_0 through the step and RK4 gives rho_0 (1 - 2 e dt).
  auto nodes = block_2d(10, 0.1, 0.0);
  const Real e = 1e-3;
  {
    auto x = spsph::test::to_host(nodes.position);
    auto u = Kokkos::create_mirror_view(nodes.velocity);
    for (std::size_t i = 0; i < nodes.size(); ++i) u(i, 0) = e * x(i, 0), u(i, 1) = e * x(i, 1);
    Kokkos::deep_copy(nodes.velocity, u);
  }
  spsph::LinearElastic soft;
  soft.young_modulus = 1.0;  // negligible stresses over one step
  soft.poisson_ratio = 0.3;
  spsph::StandardSphSettings<2> settings;
  settings.dt = 1e-3;
  settings.smoothing_length = 0.12;
  settings.cspm = true;
  settings.continuity_density = true;
  settings.update_positions = false;
  spsph::StandardSphSolver<2, spsph::LinearElastic, spsph::CubicSplineKernel<2>, Exec> solver(
      nodes, soft, spsph::CubicSplineKernel<2>(0.12), settings, spsph::NodeConstraints<2, MS>());
  solver.step();
  const auto rho = spsph::test::to_host(solver.nodes().density);
  for (std::size_t i = 0; i < nodes.size(); ++i) EXPECT_NEAR(rho(i), 2000.0 * (1 - 2 * e * 1e-3), 1e-9) << "node " << i;
}

}  // namespace

// Fixed velocities with an end time (Section 5.4's free-sides variant: the pull stops at 0.02 s):
// the value until fixed_velocity_until, zero after it; components without an end time keep theirs,
// free components and the zero-stress masks are untouched.
TEST(NodeConstraints, FixedVelocityEndsAtItsTime) {
  spsph::NodeConstraints<2, Kokkos::HostSpace> host(3);
  host.any = true;
  host.fixed_velocity_mask(0) = 0b10;  // u_y = 0.5 until 0.02 s (the pulled top)
  host.fixed_velocity(0, 1) = 0.5;
  host.fixed_velocity_until(0) = 0.02;
  host.fixed_velocity_mask(1) = 0b11;  // u = (0.1, -0.2) for the whole run
  host.fixed_velocity(1, 0) = 0.1;
  host.fixed_velocity(1, 1) = -0.2;
  host.zero_stress_mask(2) = 1u << spsph::StressLayout<2>::xy;  // node 2: only sigma_xy = 0
  spsph::NodeConstraints<2, MS> c(3);
  c.any = true;
  Kokkos::deep_copy(c.fixed_velocity_mask, host.fixed_velocity_mask);
  Kokkos::deep_copy(c.fixed_velocity, host.fixed_velocity);
  Kokkos::deep_copy(c.fixed_velocity_until, host.fixed_velocity_until);
  Kokkos::deep_copy(c.zero_stress_mask, host.zero_stress_mask);
  for (const Real t : {0.0, 0.02, 0.0201, 1.0}) {
    SCOPED_TRACE(t);
    spsph::VectorField<2, MS> u("u", 3);
    Kokkos::View<Real**, Kokkos::LayoutLeft, MS> sigma("sigma", 3, 4);
    Kokkos::deep_copy(u, 7.0);
    Kokkos::deep_copy(sigma, 3.0);
    spsph::apply_node_constraints(Exec(), c, u, sigma, t);
    const auto uh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), u);
    const auto sh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sigma);
    EXPECT_EQ(uh(0, 0), 7.0);                    // free component
    EXPECT_EQ(uh(0, 1), t <= 0.02 ? 0.5 : 0.0);  // held at zero after its end time
    EXPECT_EQ(uh(1, 0), 0.1);
    EXPECT_EQ(uh(1, 1), -0.2);
    EXPECT_EQ(uh(2, 0), 7.0);
    EXPECT_EQ(sh(2, spsph::StressLayout<2>::xy), 0.0);
    EXPECT_EQ(sh(2, spsph::StressLayout<2>::xx), 3.0);
    EXPECT_EQ(sh(0, spsph::StressLayout<2>::xy), 3.0);
  }
}

// The gravity ramp of [gravity] ramp_time (stage_momentum_parameters): g t / T up to T, then g,
// for each stage's time; no ramp: g from t = 0.
TEST(GravityRamp, RisesLinearlyToGravityAndStaysThere) {
  spsph::SphSettings<2> settings;
  settings.gravity = {0.0, -9.81};
  settings.gravity_ramp_time = 0.5;
  const auto g_at = [&](Real t) { return spsph::stage_momentum_parameters<2>(settings, 100.0, t).body_force; };
  EXPECT_EQ(g_at(0.0)[1], 0.0);
  EXPECT_DOUBLE_EQ(g_at(0.125)[1], -9.81 / 4);
  EXPECT_DOUBLE_EQ(g_at(0.25)[1], -9.81 / 2);
  EXPECT_DOUBLE_EQ(g_at(0.5)[1], -9.81);
  EXPECT_DOUBLE_EQ(g_at(2.0)[1], -9.81);  // not beyond g after the ramp
  EXPECT_EQ(g_at(2.0)[0], 0.0);
  settings.gravity_ramp_time = 0;
  EXPECT_DOUBLE_EQ(g_at(0.0)[1], -9.81);
}
