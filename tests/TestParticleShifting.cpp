// Particle shifting (Xu and Yu 2018, thesis Eqs. (4.91)-(4.97), kernels/ParticleShifting.hpp): no
// shift inside a uniform lattice, a displaced node is pushed back, no shift along the free-surface
// normal, dummy nodes count in grad C, the Taylor correction is exact for linear fields, the cap
// holds, an O(N^2) host reference, and Serial/OpenMP give bitwise-identical results.

#include "TestCommon.hpp"

#include <spsph/core/Lattice.hpp>
#include <spsph/core/SmallMatrix.hpp>
#include <spsph/core/SmoothingKernel.hpp>
#include <spsph/core/StressLayout.hpp>
#include <spsph/kernels/FreeSurface.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/ParticleShifting.hpp>

#include <array>
#include <cmath>
#include <cstring>
#include <vector>

namespace {

using spsph::Real;
using spsph::test::to_host;
using L2 = spsph::StressLayout<2>;
constexpr int NS = L2::count;

using Backends2D = spsph::test::BackendsInDims<2>;

constexpr Real dx = 0.1;
constexpr Real h = 1.2 * dx;
constexpr Real rho0 = 2000;

/// Linear fields: u = u0 + A x, sigma_s = s0_s + G_s . x (all four components, zz included),
/// phi = p0 + g . x.
constexpr Real u0[2] = {1.0, 0.5};
constexpr Real A[2][2] = {{0.3, -0.7}, {0.45, 0.2}};
constexpr Real s0[NS] = {-1000, -2500, 150, -1200};
constexpr Real G[NS][2] = {{120, -340}, {-80, 900}, {55, 20}, {-300, 410}};
constexpr Real p0 = 0.01, gp[2] = {0.02, -0.05};

Real u_exact(const Real* x, int a) { return u0[a] + A[a][0] * x[0] + A[a][1] * x[1]; }
Real s_exact(const Real* x, int s) { return s0[s] + G[s][0] * x[0] + G[s][1] * x[1]; }
Real p_exact(const Real* x) { return p0 + gp[0] * x[0] + gp[1] * x[1]; }

/// A cell-centred nx x ny block at the origin (node k at lattice (k % nx, k / nx)).
template <class MS>
spsph::NodeSet<2, MS> make_block(int nx, int ny, Real jitter = 0, std::uint64_t seed = 3) {
  spsph::LatticeBlock<2> b;
  b.count[0] = nx;
  b.count[1] = ny;
  b.spacing = dx;
  b.density = rho0;
  b.placement = spsph::LatticePlacement::CellCentred;
  auto nodes = spsph::make_lattice_nodes<2, MS>(b);
  if (jitter > 0) spsph::jitter_positions(nodes.position, jitter * dx, seed);
  return nodes;
}

/// Node state: velocity u (linear unless `uniform`), stress and scalar linear in x.
template <class MS>
struct State {
  spsph::NodeSet<2, MS> nodes;
  spsph::ComponentField<NS, MS> stress;
  spsph::ScalarField<MS> scalar;
};

template <class MS>
State<MS> make_state(const spsph::NodeSet<2, MS>& nodes, bool uniform) {
  State<MS> st{nodes, spsph::ComponentField<NS, MS>("stress", nodes.size()),
               spsph::ScalarField<MS>("phi", nodes.size())};
  const auto x = to_host(nodes.position);
  auto u = Kokkos::create_mirror_view(nodes.velocity);
  auto s = Kokkos::create_mirror_view(st.stress);
  auto p = Kokkos::create_mirror_view(st.scalar);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const Real xi[2] = {x(i, 0), x(i, 1)};
    for (int a = 0; a < 2; ++a) u(i, a) = uniform ? u0[a] : u_exact(xi, a);
    for (int c = 0; c < NS; ++c) s(i, c) = uniform ? s0[c] : s_exact(xi, c);
    p(i) = uniform ? p0 : p_exact(xi);
  }
  Kokkos::deep_copy(nodes.velocity, u);
  Kokkos::deep_copy(st.stress, s);
  Kokkos::deep_copy(st.scalar, p);
  return st;
}

/// Free-surface flags and normals of `nodes` (with optional dummies).
template <class MS>
struct Surface {
  spsph::FlagField<MS> flag;
  spsph::VectorField<2, MS> normal;
  std::size_t count = 0;
};

template <class Exec, class MS>
Surface<MS> detect(const spsph::NodeSet<2, MS>& nodes, const spsph::NeighbourList<MS>& list,
                   const spsph::DummySources<2, MS>& dummies) {
  Surface<MS> s{spsph::FlagField<MS>("flag", nodes.size()), spsph::VectorField<2, MS>("normal", nodes.size())};
  spsph::ScalarField<MS> lambda("lambda", nodes.size());
  s.count = spsph::detect_free_surface(Exec(), list, nodes.position, nodes.mass, nodes.density, dummies,
                                       spsph::CubicSplineKernel<2>(h), s.flag, lambda, s.normal);
  return s;
}

/// Three rows of dummies (spacing dx) below a cell-centred block of nx columns at the origin.
template <class Exec, class MS>
spsph::DummySources<2, MS> dummy_rows_below(const spsph::NodeSet<2, MS>& nodes, int nx) {
  spsph::DummySources<2, MS> d;
  const std::size_t n = static_cast<std::size_t>(3 * nx);
  d.position = spsph::VectorField<2, MS>("dummy.position", n);
  d.mass = spsph::ScalarField<MS>("dummy.mass", n);
  d.density = spsph::ScalarField<MS>("dummy.density", n);
  auto x = Kokkos::create_mirror_view(d.position);
  auto m = Kokkos::create_mirror_view(d.mass);
  auto rho = Kokkos::create_mirror_view(d.density);
  for (int r = 0; r < 3; ++r)
    for (int i = 0; i < nx; ++i) {
      const std::size_t k = static_cast<std::size_t>(r * nx + i);
      x(k, 0) = (i + 0.5) * dx;
      x(k, 1) = (0.5 - (r + 1)) * dx;
      m(k) = dx * dx * rho0;
      rho(k) = rho0;
    }
  Kokkos::deep_copy(d.position, x);
  Kokkos::deep_copy(d.mass, m);
  Kokkos::deep_copy(d.density, rho);
  d.list = spsph::find_neighbours(Exec(), nodes.position, d.position, 2 * h);
  return d;
}

template <class Exec, class MS>
spsph::NeighbourList<MS> node_list(const spsph::NodeSet<2, MS>& nodes) {
  return spsph::find_neighbours(Exec(), nodes.position, nodes.position, 2 * h);
}

int depth(std::size_t k, int nx, int ny) {
  const int i = static_cast<int>(k % static_cast<std::size_t>(nx)),
            j = static_cast<int>(k / static_cast<std::size_t>(nx));
  return std::min(std::min(i, nx - 1 - i), std::min(j, ny - 1 - j));
}

template <class B>
class ParticleShifting2D : public ::testing::Test {};
TYPED_TEST_SUITE(ParticleShifting2D, Backends2D, spsph::test::BackendName);

// Inside a uniform lattice grad C = 0 by symmetry: no shift (<= 1e-12 dx) at full-support nodes,
// and for uniform u and sigma no increments anywhere; the faces do shift (the test is not vacuous).
TYPED_TEST(ParticleShifting2D, UniformLatticeInteriorDoesNotShift) {
  using MS = typename TypeParam::memory_space;
  using Exec = typename TypeParam::exec_space;
  const int nx = 20, ny = 20;
  const auto nodes = make_block<MS>(nx, ny);
  const auto st = make_state(nodes, /*uniform=*/true);
  const auto list = node_list<Exec>(nodes);
  spsph::ParticleShiftingScratch<2, MS> scratch;
  const Real largest = spsph::compute_particle_shift(
      Exec(), list, nodes.position, nodes.velocity, st.stress, nodes.mass, nodes.density, {}, {}, {},
      spsph::CubicSplineKernel<2>(h), 1e-3, spsph::ParticleShiftingParameters{}, scratch, st.scalar);
  const auto dr = to_host(scratch.shift);
  const auto du = to_host(scratch.velocity_increment);
  const auto ds = to_host(scratch.stress_increment);
  const auto dp = to_host(scratch.scalar_increment);
  Real face_max = 0;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const Real len = std::hypot(dr(k, 0), dr(k, 1));
    if (depth(k, nx, ny) >= 3) {
      EXPECT_LE(len, 1e-12 * dx) << "node " << k;
    }
    if (depth(k, nx, ny) == 0) face_max = std::max(face_max, len);
    for (int a = 0; a < 2; ++a) EXPECT_LE(std::abs(du(k, a)), 1e-14);
    for (int c = 0; c < NS; ++c) EXPECT_LE(std::abs(ds(k, c)), 1e-9);
    EXPECT_LE(std::abs(dp(k)), 1e-16);
  }
  EXPECT_GT(face_max, 1e-3 * dx);
  EXPECT_DOUBLE_EQ(largest, face_max);
}

// One interior node displaced by 0.2 dx (along x, along the diagonal, at 30 degrees) is shifted back
// towards its lattice site.
TYPED_TEST(ParticleShifting2D, DisplacedNodeIsShiftedBackTowardsItsSite) {
  using MS = typename TypeParam::memory_space;
  using Exec = typename TypeParam::exec_space;
  const int nx = 20, ny = 20;
  const std::size_t centre = static_cast<std::size_t>(10 * nx + 10);
  for (const Real angle : {0.0, spsph::math::pi / 4, spsph::math::pi / 6, 1.2 * spsph::math::pi}) {
    const auto nodes = make_block<MS>(nx, ny);
    auto x = to_host(nodes.position);
    const Real site[2] = {x(centre, 0), x(centre, 1)};
    x(centre, 0) += 0.2 * dx * std::cos(angle);
    x(centre, 1) += 0.2 * dx * std::sin(angle);
    Kokkos::deep_copy(nodes.position, x);
    const auto st = make_state(nodes, /*uniform=*/true);
    const auto list = node_list<Exec>(nodes);
    spsph::ParticleShiftingScratch<2, MS> scratch(nodes.size());
    spsph::compute_particle_shift(Exec(), list, nodes.position, nodes.velocity, st.stress, nodes.mass, nodes.density,
                                  {}, {}, {}, spsph::CubicSplineKernel<2>(h), 1e-3, spsph::ParticleShiftingParameters{},
                                  scratch);
    const auto dr = to_host(scratch.shift);
    const Real back[2] = {site[0] - x(centre, 0), site[1] - x(centre, 1)};
    const Real dot = dr(centre, 0) * back[0] + dr(centre, 1) * back[1];
    EXPECT_GT(dot, 0) << "angle " << angle;
    EXPECT_GT(dot / (std::hypot(dr(centre, 0), dr(centre, 1)) * 0.2 * dx), 0.9) << "angle " << angle;
  }
}

// At free-surface nodes of a jittered block the shift has no normal component (round-off), while the
// unprojected shift there has one; the tangential part is left as it was.
TYPED_TEST(ParticleShifting2D, NoShiftAlongTheFreeSurfaceNormal) {
  using MS = typename TypeParam::memory_space;
  using Exec = typename TypeParam::exec_space;
  const auto nodes = make_block<MS>(20, 10, 0.1);
  const auto st = make_state(nodes, /*uniform=*/false);
  const auto list = node_list<Exec>(nodes);
  const auto surface = detect<Exec>(nodes, list, {});
  ASSERT_GT(surface.count, 40u);
  const spsph::CubicSplineKernel<2> w(h);
  spsph::ParticleShiftingScratch<2, MS> projected, free;
  spsph::compute_particle_shift(Exec(), list, nodes.position, nodes.velocity, st.stress, nodes.mass, nodes.density, {},
                                surface.flag, surface.normal, w, 1e-3, spsph::ParticleShiftingParameters{}, projected);
  spsph::compute_particle_shift(Exec(), list, nodes.position, nodes.velocity, st.stress, nodes.mass, nodes.density, {},
                                {}, {}, w, 1e-3, spsph::ParticleShiftingParameters{}, free);
  const auto flag = to_host(surface.flag);
  const auto n = to_host(surface.normal);
  const auto dr = to_host(projected.shift);
  const auto dr_free = to_host(free.shift);
  Real largest_free_normal = 0;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    if (flag(k)) {
      const Real along = dr(k, 0) * n(k, 0) + dr(k, 1) * n(k, 1);
      const Real along_free = dr_free(k, 0) * n(k, 0) + dr_free(k, 1) * n(k, 1);
      EXPECT_LE(std::abs(along), 1e-15 * dx) << "node " << k;
      largest_free_normal = std::max(largest_free_normal, std::abs(along_free));
      for (int d = 0; d < 2; ++d)  // (I - n n) dr_free
        EXPECT_NEAR(dr(k, d), dr_free(k, d) - along_free * n(k, d), 1e-15 * dx) << "node " << k;
    } else {
      for (int d = 0; d < 2; ++d) EXPECT_EQ(dr(k, d), dr_free(k, d));
    }
  }
  EXPECT_GT(largest_free_normal, 1e-3 * dx);
}

// Dummy nodes count in grad C: with three rows of dummies below a lattice block, the nodes of the
// bottom three rows with full support get no shift (<= 1e-12 dx); without them the bottom row would
// be pushed down into the wall (shifting moves nodes towards lower concentration).
TYPED_TEST(ParticleShifting2D, DummiesCountInTheConcentrationGradient) {
  using MS = typename TypeParam::memory_space;
  using Exec = typename TypeParam::exec_space;
  const int nx = 20, ny = 10;
  const auto nodes = make_block<MS>(nx, ny);
  const auto st = make_state(nodes, /*uniform=*/true);
  const auto list = node_list<Exec>(nodes);
  const auto dummies = dummy_rows_below<Exec>(nodes, nx);
  const spsph::CubicSplineKernel<2> w(h);
  spsph::ParticleShiftingScratch<2, MS> with, without;
  spsph::compute_particle_shift(Exec(), list, nodes.position, nodes.velocity, st.stress, nodes.mass, nodes.density,
                                dummies, {}, {}, w, 1e-3, spsph::ParticleShiftingParameters{}, with);
  spsph::compute_particle_shift(Exec(), list, nodes.position, nodes.velocity, st.stress, nodes.mass, nodes.density, {},
                                {}, {}, w, 1e-3, spsph::ParticleShiftingParameters{}, without);
  const auto dr = to_host(with.shift);
  const auto dr0 = to_host(without.shift);
  for (int i = 3; i < nx - 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const std::size_t k = static_cast<std::size_t>(j * nx + i);
      EXPECT_LE(std::hypot(dr(k, 0), dr(k, 1)), 1e-12 * dx) << "node (" << i << ", " << j << ")";
    }
    EXPECT_LT(dr0(static_cast<std::size_t>(i), 1), -1e-3 * dx) << "bottom node " << i;
  }
}

// The Taylor correction carries linear fields exactly: after shift_particles on a jittered block,
// u_i = u0 + A x_i', sigma_i = s0 + G x_i' (every component, zz too) and phi_i = p0 + g . x_i' at
// every node (within 1e-10 of the field scale); with the raw gradient (no renormalisation) it is
// only first-order accurate inside.
TYPED_TEST(ParticleShifting2D, TaylorCorrectionIsExactForLinearFields) {
  using MS = typename TypeParam::memory_space;
  using Exec = typename TypeParam::exec_space;
  const int nx = 20, ny = 14;
  for (const bool corrected : {true, false}) {
    const auto nodes = make_block<MS>(nx, ny, 0.15);
    const auto st = make_state(nodes, /*uniform=*/false);
    auto x_old = Kokkos::create_mirror(nodes.position);  // a copy, also where the mirror would alias
    Kokkos::deep_copy(x_old, nodes.position);
    const auto list = node_list<Exec>(nodes);
    const auto surface = detect<Exec>(nodes, list, {});
    spsph::ParticleShiftingParameters params;
    params.corrected_gradient = corrected;
    spsph::ParticleShiftingScratch<2, MS> scratch;
    const Real largest = spsph::shift_particles(Exec(), list, nodes.position, nodes.velocity, st.stress, nodes.mass,
                                                nodes.density, {}, surface.flag, surface.normal,
                                                spsph::CubicSplineKernel<2>(h), 2e-3, params, scratch, st.scalar);
    EXPECT_GT(largest, 0.02 * dx);
    EXPECT_LE(largest, 0.1 * h * (1 + 1e-12));
    const auto x = to_host(nodes.position);
    const auto u = to_host(nodes.velocity);
    const auto s = to_host(st.stress);
    const auto p = to_host(st.scalar);
    const auto dr = to_host(scratch.shift);
    Real worst_u = 0, worst_s = 0, worst_p = 0;
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const Real xk[2] = {x(k, 0), x(k, 1)};
      for (int d = 0; d < 2; ++d) EXPECT_DOUBLE_EQ(x(k, d), x_old(k, d) + dr(k, d));
      if (!corrected && depth(k, nx, ny) < 3) continue;
      // std::max drops a NaN: check the samples themselves.
      bool finite = std::isfinite(p(k));
      for (int a = 0; a < 2; ++a) finite = finite && std::isfinite(u(k, a));
      for (int c = 0; c < NS; ++c) finite = finite && std::isfinite(s(k, c));
      EXPECT_TRUE(finite) << "node " << k;
      for (int a = 0; a < 2; ++a) worst_u = std::max(worst_u, std::abs(u(k, a) - u_exact(xk, a)));
      for (int c = 0; c < NS; ++c) worst_s = std::max(worst_s, std::abs(s(k, c) - s_exact(xk, c)) / 1000);
      worst_p = std::max(worst_p, std::abs(p(k) - p_exact(xk)) / p0);
    }
    if (corrected) {
      EXPECT_LE(worst_u, 1e-10);
      EXPECT_LE(worst_s, 1e-10);
      EXPECT_LE(worst_p, 1e-10);
    } else {
      // Measured 2.94e-4 (u) and 2.86e-4 (sigma, relative to its 1000 Pa scale).
      EXPECT_GT(worst_u, 1e-6);
      EXPECT_GT(worst_s, 1e-6);
      EXPECT_LT(worst_u, 8e-4);
      EXPECT_LT(worst_s, 8e-4);
    }
  }
}

// The cap: with a huge dt every |dr| <= f h, reached by some nodes (f = 0.1 and 0.05); without a
// cap the shift is larger.
TYPED_TEST(ParticleShifting2D, CapLimitsTheShift) {
  using MS = typename TypeParam::memory_space;
  using Exec = typename TypeParam::exec_space;
  const auto nodes = make_block<MS>(20, 10, 0.2);
  const auto st = make_state(nodes, /*uniform=*/false);
  const auto list = node_list<Exec>(nodes);
  for (const Real f : {0.1, 0.05, 0.0}) {
    spsph::ParticleShiftingParameters params;
    params.max_shift = f;
    spsph::ParticleShiftingScratch<2, MS> scratch;
    const Real largest =
        spsph::compute_particle_shift(Exec(), list, nodes.position, nodes.velocity, st.stress, nodes.mass,
                                      nodes.density, {}, {}, {}, spsph::CubicSplineKernel<2>(h), 1.0, params, scratch);
    const auto dr = to_host(scratch.shift);
    Real seen = 0;
    int at_cap = 0;
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const Real len = std::hypot(dr(k, 0), dr(k, 1));
      EXPECT_TRUE(std::isfinite(len)) << "node " << k;  // std::max would drop a NaN
      seen = std::max(seen, len);
      if (f > 0) {
        EXPECT_LE(len, f * h * (1 + 1e-12)) << "node " << k;
        at_cap += len > f * h * (1 - 1e-12) ? 1 : 0;
      }
    }
    EXPECT_NEAR(largest, seen, 1e-14 * seen);
    if (f > 0) {
      EXPECT_NEAR(largest, f * h, 1e-12 * h);
      EXPECT_GT(at_cap, 10);
    } else {
      // Uncapped at dt = 1 s: measured 6.66 m = 55 h. Finite and of that order.
      EXPECT_TRUE(std::isfinite(largest));
      EXPECT_GT(largest, 0.5 * h);
      EXPECT_LT(largest, 150 * h);
    }
  }
}

// dr and du against a serial O(N^2) host evaluation (all node pairs, all dummy pairs, index order) on
// a jittered block with dummies below and the detected free surface.
TYPED_TEST(ParticleShifting2D, MatchesSerialBruteForce) {
  using MS = typename TypeParam::memory_space;
  using Exec = typename TypeParam::exec_space;
  const int nx = 20, ny = 10;
  const Real dt = 1.5e-3;
  const auto nodes = make_block<MS>(nx, ny, 0.2, 17);
  const auto st = make_state(nodes, /*uniform=*/false);
  const auto list = node_list<Exec>(nodes);
  const auto dummies = dummy_rows_below<Exec>(nodes, nx);
  const auto surface = detect<Exec>(nodes, list, dummies);
  const spsph::CubicSplineKernel<2> w(h);
  const spsph::ParticleShiftingParameters params;
  spsph::ParticleShiftingScratch<2, MS> scratch;
  spsph::compute_particle_shift(Exec(), list, nodes.position, nodes.velocity, st.stress, nodes.mass, nodes.density,
                                dummies, surface.flag, surface.normal, w, dt, params, scratch);
  const auto dr = to_host(scratch.shift);
  const auto du = to_host(scratch.velocity_increment);
  const auto x = to_host(nodes.position);
  const auto u = to_host(nodes.velocity);
  const auto m = to_host(nodes.mass);
  const auto rho = to_host(nodes.density);
  const auto xd = to_host(dummies.position);
  const auto md = to_host(dummies.mass);
  const auto rhod = to_host(dummies.density);
  const auto flag = to_host(surface.flag);
  const auto n = to_host(surface.normal);
  int capped = 0, projected = 0;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    Real grad_c[2] = {}, b[2][2] = {}, gu[2][2] = {};
    auto pair = [&](Real xj0, Real xj1, Real vol, bool material, std::size_t j) {
      const Real xij[2] = {x(i, 0) - xj0, x(i, 1) - xj1};
      const Real r = std::hypot(xij[0], xij[1]);
      if (!(r < 2 * h) || r == 0) return;
      const Real f = w.derivative(r) / r;
      const Real dw[2] = {f * xij[0], f * xij[1]};
      for (int c = 0; c < 2; ++c) grad_c[c] += vol * dw[c];
      if (!material) return;
      for (int a = 0; a < 2; ++a)
        for (int c = 0; c < 2; ++c) {
          b[a][c] -= vol * xij[a] * dw[c];
          gu[a][c] += vol * (u(j, a) - u(i, a)) * dw[c];
        }
    };
    for (std::size_t j = 0; j < nodes.size(); ++j) pair(x(j, 0), x(j, 1), m(j) / rho(j), true, j);
    for (std::size_t j = 0; j < xd.extent(0); ++j) pair(xd(j, 0), xd(j, 1), md(j) / rhod(j), false, j);
    const Real speed = std::hypot(u(i, 0), u(i, 1));
    Real ref[2] = {-5 * h * speed * dt * grad_c[0], -5 * h * speed * dt * grad_c[1]};
    if (flag(i)) {
      const Real along = ref[0] * n(i, 0) + ref[1] * n(i, 1);
      for (int d = 0; d < 2; ++d) ref[d] -= along * n(i, d);
      ++projected;
    }
    const Real len = std::hypot(ref[0], ref[1]);
    if (len > 0.1 * h) {
      for (int d = 0; d < 2; ++d) ref[d] *= 0.1 * h / len;
      ++capped;
    }
    ASSERT_TRUE(spsph::invert_small_matrix<2>(b));
    for (int d = 0; d < 2; ++d) EXPECT_NEAR(dr(i, d), ref[d], 1e-13 * dx) << "node " << i;
    for (int a = 0; a < 2; ++a) {
      Real ref_du = 0;  // sum_b (sum_c g_ac M_cb) dr_b
      for (int bb = 0; bb < 2; ++bb)
        for (int c = 0; c < 2; ++c) ref_du += gu[a][c] * b[c][bb] * ref[bb];
      EXPECT_NEAR(du(i, a), ref_du, 1e-12) << "node " << i;
    }
  }
  EXPECT_GT(projected, 20);
  EXPECT_EQ(capped, 0);  // dt keeps this case below the cap: the reference checks the law itself
}

// The scratch is reused (no reallocation) across steps of the same size.
TYPED_TEST(ParticleShifting2D, ScratchIsReused) {
  using MS = typename TypeParam::memory_space;
  using Exec = typename TypeParam::exec_space;
  const auto nodes = make_block<MS>(12, 8, 0.1);
  const auto st = make_state(nodes, false);
  const auto list = node_list<Exec>(nodes);
  spsph::ParticleShiftingScratch<2, MS> scratch(nodes.size());
  const auto* before = scratch.shift.data();
  for (int step = 0; step < 2; ++step)
    spsph::shift_particles(Exec(), list, nodes.position, nodes.velocity, st.stress, nodes.mass, nodes.density, {}, {},
                           {}, spsph::CubicSplineKernel<2>(h), 1e-3, spsph::ParticleShiftingParameters{}, scratch);
  EXPECT_EQ(scratch.shift.data(), before);
  EXPECT_EQ(scratch.size(), nodes.size());
}

// Detection + shift + apply on a jittered block are bitwise identical on Serial and OpenMP (gathers
// only: no node reads a neighbour's shifted state).
TEST(ParticleShiftingDeterminism, SerialAndOpenMPAreBitwiseIdentical) {
#if defined(KOKKOS_ENABLE_SERIAL) && defined(KOKKOS_ENABLE_OPENMP)
  auto run = [](auto exec_tag) {
    using Exec = decltype(exec_tag);
    using MS = typename Exec::memory_space;
    const auto nodes = make_block<MS>(24, 16, 0.25, 23);
    const auto st = make_state(nodes, false);
    const auto list = node_list<Exec>(nodes);
    const auto dummies = dummy_rows_below<Exec>(nodes, 24);
    const auto surface = detect<Exec>(nodes, list, dummies);
    spsph::ParticleShiftingScratch<2, MS> scratch;
    spsph::shift_particles(Exec(), list, nodes.position, nodes.velocity, st.stress, nodes.mass, nodes.density, dummies,
                           surface.flag, surface.normal, spsph::CubicSplineKernel<2>(h), 5e-3,
                           spsph::ParticleShiftingParameters{}, scratch, st.scalar);
    const auto x = to_host(nodes.position);
    const auto u = to_host(nodes.velocity);
    const auto s = to_host(st.stress);
    const auto p = to_host(st.scalar);
    std::vector<Real> out;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      for (int d = 0; d < 2; ++d) out.push_back(x(i, d)), out.push_back(u(i, d));
      for (int c = 0; c < NS; ++c) out.push_back(s(i, c));
      out.push_back(p(i));
    }
    return out;
  };
  const auto serial = run(Kokkos::Serial());
  const auto openmp = run(Kokkos::OpenMP());
  ASSERT_EQ(serial.size(), openmp.size());
  EXPECT_EQ(std::memcmp(serial.data(), openmp.data(), serial.size() * sizeof(Real)), 0);
#else
  GTEST_SKIP() << "needs both the Serial and OpenMP backends";
#endif
}

}  // namespace
