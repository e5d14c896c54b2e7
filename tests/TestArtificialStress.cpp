// Artificial stress of Monaghan (2000) / Gray et al. (2001), thesis Eqs. (4.82)-(4.90): the tensor R
// against analytic states (compression, uniaxial tension, pure shear, rotated states, the Eq. (4.85)
// erratum), and the momentum term against an O(N^2) host reference on jittered 1D and 2D lattices.

#include "TestCommon.hpp"

#include <spsph/core/ArtificialStress.hpp>
#include <spsph/core/SmoothingKernel.hpp>
#include <spsph/core/StressLayout.hpp>
#include <spsph/kernels/ArtificialStress.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/PairKernelCache.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace {

using spsph::Real;
using Exec = spsph::DefaultExecSpace;
using MS = Exec::memory_space;

constexpr double pi = 3.14159265358979323846;

using Mat2 = Real[2][2];

void r2(Real sxx, Real syy, Real sxy, Real rho, Real eps, Mat2& R) {
  const Real s[2][2] = {{sxx, sxy}, {sxy, syy}};
  spsph::artificial_stress<2>(s, rho, eps, R);
}

/// Q diag(a, b) Q^T with Q the rotation by phi: the tensor whose principal values a, b lie along
/// (cos phi, sin phi) and (-sin phi, cos phi).
void rotated_diag(Real a, Real b, Real phi, Mat2& m) {
  const Real c = std::cos(phi), s = std::sin(phi);
  m[0][0] = a * c * c + b * s * s;
  m[1][1] = a * s * s + b * c * c;
  m[0][1] = m[1][0] = (a - b) * s * c;
}

/// Independent host reference: the thesis equations evaluated with std::atan2 / cos / sin (Eq. (4.85)
/// corrected).
void reference_r2(Real sxx, Real syy, Real sxy, Real rho, Real eps, Mat2& R) {
  const Real theta = 0.5 * std::atan2(2 * sxy, sxx - syy);
  const Real c = std::cos(theta), s = std::sin(theta);
  const Real pxx = c * c * sxx + 2 * s * c * sxy + s * s * syy;
  const Real pyy = s * s * sxx - 2 * s * c * sxy + c * c * syy;
  const Real rxx = pxx > 0 ? -eps * pxx / (rho * rho) : 0;
  const Real ryy = pyy > 0 ? -eps * pyy / (rho * rho) : 0;
  R[0][0] = rxx * c * c + ryy * s * s;
  R[1][1] = rxx * s * s + ryy * c * c;
  R[0][1] = R[1][0] = (rxx - ryy) * s * c;
}

void expect_mat_near(const Mat2& got, const Mat2& want, Real tol, const char* what) {
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) EXPECT_NEAR(got[a][b], want[a][b], tol) << what << " component " << a << b;
}

const Real rho = 2000, eps = 0.5;
const Real unit = eps / (rho * rho);  // |R| per Pa of tension

// ---------------------------------------------------------------------------------------------------
// The tensor R

TEST(ArtificialStressTensor, CompressionGivesZero) {
  const Real states[][3] = {{-1e5, -2e5, 0}, {-1e5, -1e5, 0}, {-3e5, -1e5, 5e4}, {-1e5, -1e5, 9.9e4}, {0, 0, 0}};
  for (const auto& st : states) {
    Mat2 R;
    r2(st[0], st[1], st[2], rho, eps, R);
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) EXPECT_EQ(R[a][b], 0.0) << st[0] << " " << st[1] << " " << st[2];
  }
  Real R1[1][1];
  const Real s1[1][1] = {{-1e5}};
  spsph::artificial_stress<1>(s1, rho, eps, R1);
  EXPECT_EQ(R1[0][0], 0.0);
}

TEST(ArtificialStressTensor, UniaxialTension) {
  const Real s = 1e5;
  Mat2 R;
  r2(s, 0, 0, rho, eps, R);
  EXPECT_NEAR(R[0][0], -eps * s / (rho * rho), 1e-15 * unit * s);
  EXPECT_EQ(R[1][1], 0.0);  // the printed Eq. (4.85) would give R'_xx here
  EXPECT_EQ(R[0][1], 0.0);
  EXPECT_EQ(R[1][0], 0.0);
  // Tension along y, compression along x: theta = 90 degrees.
  r2(-2 * s, s, 0, rho, eps, R);
  EXPECT_NEAR(R[0][0], 0.0, 1e-15 * unit * s);
  EXPECT_NEAR(R[1][1], -eps * s / (rho * rho), 1e-15 * unit * s);
  EXPECT_NEAR(R[0][1], 0.0, 1e-15 * unit * s);
}

TEST(ArtificialStressTensor, PureShear) {
  for (const Real tau : {2e5, -2e5}) {
    Mat2 R;
    r2(0, 0, tau, rho, eps, R);
    // Principal stresses +|tau| along (1, sign(tau)) / sqrt 2 and -|tau| across it (theta = +-45
    // degrees): R = rotation of diag(-eps |tau| / rho^2, 0).
    const Real rp = -eps * std::abs(tau) / (rho * rho);
    const Real sign = tau > 0 ? 1 : -1;
    const Mat2 want = {{0.5 * rp, 0.5 * rp * sign}, {0.5 * rp * sign, 0.5 * rp}};
    expect_mat_near(R, want, 1e-15 * unit * std::abs(tau), "pure shear");
    // The repulsion acts along the tensile principal direction only: R . n_compressive = 0.
    const Real n[2] = {-sign / std::sqrt(2.0), 1 / std::sqrt(2.0)};
    EXPECT_NEAR(R[0][0] * n[0] + R[0][1] * n[1], 0.0, 1e-15 * unit * std::abs(tau));
    EXPECT_NEAR(R[1][0] * n[0] + R[1][1] * n[1], 0.0, 1e-15 * unit * std::abs(tau));
  }
}

TEST(ArtificialStressTensor, RotationCovariance) {
  spsph::test::Random rng(4242);
  for (int trial = 0; trial < 500; ++trial) {
    const Real phi = 2 * pi * rng.uniform();
    const Real a = 2e5 * (rng.uniform() - 0.4), b = 2e5 * (rng.uniform() - 0.6);
    Mat2 sigma, R, want, ref;
    rotated_diag(a, b, phi, sigma);
    r2(sigma[0][0], sigma[1][1], sigma[0][1], rho, eps, R);
    rotated_diag(a > 0 ? -eps * a / (rho * rho) : 0, b > 0 ? -eps * b / (rho * rho) : 0, phi, want);
    const Real tol = 1e-12 * unit * 2e5;
    expect_mat_near(R, want, tol, "Q R'(diag) Q^T");
    reference_r2(sigma[0][0], sigma[1][1], sigma[0][1], rho, eps, ref);
    expect_mat_near(R, ref, tol, "atan2 reference");
    EXPECT_EQ(R[0][1], R[1][0]);
  }
}

TEST(ArtificialStressTensor, MajorPrincipalStressIsAlongThetaAxis) {
  // With 2 theta = atan2(2 s_xy, s_xx - s_yy), s'_xx >= s'_yy always (so s'_yy > 0 > s'_xx cannot
  // occur); the rotation diagonalises the stress.
  spsph::test::Random rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const Real sxx = rng.uniform() - 0.5, syy = rng.uniform() - 0.5, sxy = rng.uniform() - 0.5;
    const auto rot = spsph::principal_rotation_2d(sxx, syy, sxy);
    EXPECT_NEAR(rot.cc + rot.ss, 1.0, 1e-15);
    EXPECT_NEAR(rot.sc * rot.sc, rot.cc * rot.ss, 1e-15);
    const Real pxx = rot.cc * sxx + 2 * rot.sc * sxy + rot.ss * syy;
    const Real pyy = rot.ss * sxx - 2 * rot.sc * sxy + rot.cc * syy;
    const Real pxy = rot.sc * (syy - sxx) + (rot.cc - rot.ss) * sxy;  // s'_xy
    EXPECT_GE(pxx, pyy);
    EXPECT_NEAR(pxy, 0.0, 1e-15);
    const Real mean = 0.5 * (sxx + syy), q = std::hypot(0.5 * (sxx - syy), sxy);
    EXPECT_NEAR(pxx, mean + q, 1e-15);
    EXPECT_NEAR(pyy, mean - q, 1e-15);
  }
}

TEST(ArtificialStressTensor, ErratumRyyUsesPrincipalRyy) {
  // Both principal stresses tensile and different: R_yy = R'_xx sin^2 + R'_yy cos^2 (corrected
  // Eq. (4.85)); the printed R'_xx (sin^2 + cos^2) = R'_xx would be wrong by a factor 3 at theta = 0.
  const Real s = 1e5;
  Mat2 R;
  r2(3 * s, s, 0, rho, eps, R);
  EXPECT_NEAR(R[0][0], -3 * eps * s / (rho * rho), 1e-15 * unit * s);
  EXPECT_NEAR(R[1][1], -eps * s / (rho * rho), 1e-15 * unit * s);
  EXPECT_NEAR(R[0][1], 0.0, 1e-15 * unit * s);
  // The same principal state rotated by 30 degrees.
  const Real theta = pi / 6, c2 = std::cos(theta) * std::cos(theta), s2 = std::sin(theta) * std::sin(theta);
  Mat2 sigma;
  rotated_diag(3 * s, s, theta, sigma);
  r2(sigma[0][0], sigma[1][1], sigma[0][1], rho, eps, R);
  const Real rxx = -3 * eps * s / (rho * rho), ryy = -eps * s / (rho * rho);
  EXPECT_NEAR(R[1][1], rxx * s2 + ryy * c2, 1e-14 * unit * s);
  EXPECT_GT(std::abs(R[1][1] - rxx), 0.5 * unit * s);  // distinguishable from the misprint
  EXPECT_NEAR(R[0][0], rxx * c2 + ryy * s2, 1e-14 * unit * s);
  EXPECT_NEAR(R[0][1], (rxx - ryy) * std::sin(theta) * std::cos(theta), 1e-14 * unit * s);
}

TEST(ArtificialStressTensor, IsotropicAndExtremeMagnitudes) {
  Mat2 R;
  r2(1e5, 1e5, 0, rho, eps, R);  // s_xx == s_yy, s_xy == 0: theta = 0
  const Mat2 iso = {{-eps * 1e5 / (rho * rho), 0}, {0, -eps * 1e5 / (rho * rho)}};
  expect_mat_near(R, iso, 1e-15 * unit * 1e5, "isotropic tension");
  for (const Real scale : {1e-300, 1e-170, 1e170, 1e300}) {
    r2(scale, 0.5 * scale, 0.25 * scale, 1, 1, R);
    Mat2 ref;
    reference_r2(1, 0.5, 0.25, 1, 1, ref);
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) {
        EXPECT_TRUE(std::isfinite(R[a][b])) << scale;
        EXPECT_NEAR(R[a][b] / scale, ref[a][b], 1e-12) << scale;
      }
  }
  r2(1e5, 1e5, 1e-300, rho, eps, R);  // near-isotropic: no 0/0
  expect_mat_near(R, iso, 1e-15 * unit * 1e5, "near-isotropic tension");
}

TEST(ArtificialStressTensor, OneDimensional) {
  Real R[1][1];
  const Real tension[1][1] = {{3e5}}, zero[1][1] = {{0}};
  spsph::artificial_stress<1>(tension, rho, eps, R);
  EXPECT_DOUBLE_EQ(R[0][0], -eps * 3e5 / (rho * rho));
  spsph::artificial_stress<1>(zero, rho, eps, R);
  EXPECT_EQ(R[0][0], 0.0);
}

// ---------------------------------------------------------------------------------------------------
// The kernels

template <int Dim>
struct Particles {
  static constexpr int count = spsph::StressLayout<Dim>::count;
  int n = 0;
  Real dx = 0.1;
  spsph::VectorField<Dim, MS> position;
  spsph::ScalarField<MS> mass, density;
  spsph::ComponentField<count, MS> stress;
};

/// A jittered lattice (8 x 8 in 2D, 20 in 1D) with random densities and stresses that are tensile
/// at some nodes, compressive at others; masses rho0 dx^Dim, varied unless `equal_mass`.
template <int Dim>
Particles<Dim> make_setup(std::uint64_t seed, bool equal_mass) {
  Particles<Dim> s;
  const int side = Dim == 1 ? 20 : 8;
  s.n = Dim == 1 ? side : side * side;
  s.position = spsph::VectorField<Dim, MS>("x", s.n);
  s.mass = spsph::ScalarField<MS>("m", s.n);
  s.density = spsph::ScalarField<MS>("rho", s.n);
  s.stress = spsph::ComponentField<Particles<Dim>::count, MS>("stress", s.n);
  auto x = Kokkos::create_mirror_view(s.position);
  auto m = Kokkos::create_mirror_view(s.mass);
  auto d = Kokkos::create_mirror_view(s.density);
  auto st = Kokkos::create_mirror_view(s.stress);
  spsph::test::Random rng(seed);
  const Real vol = Dim == 1 ? s.dx : s.dx * s.dx;
  for (int i = 0; i < s.n; ++i) {
    const int ix = i % side, iy = i / side;
    x(i, 0) = (ix + 0.5) * s.dx + 0.2 * s.dx * (rng.uniform() - 0.5);
    if constexpr (Dim == 2) x(i, 1) = (iy + 0.5) * s.dx + 0.2 * s.dx * (rng.uniform() - 0.5);
    (void)iy;
    d(i) = 2000 * (0.9 + 0.2 * rng.uniform());
    m(i) = equal_mass ? 2000 * vol : d(i) * vol;
    const bool compressive = i % 5 == 0;  // some nodes with R = 0
    for (int c = 0; c < Particles<Dim>::count; ++c)
      st(i, c) = compressive && c != spsph::StressLayout<Dim>::zz ? -1e5 * (1 + rng.uniform()) : 0;
    if (!compressive) {
      st(i, 0) = 2e5 * (rng.uniform() - 0.3);
      st(i, 1) = 2e5 * (rng.uniform() - 0.5);
      if constexpr (Dim == 2) st(i, spsph::StressLayout<2>::xy) = 1e5 * (rng.uniform() - 0.5);
    }
    if constexpr (Dim == 2)
      if (compressive) st(i, spsph::StressLayout<2>::xy) = 1e4 * (rng.uniform() - 0.5);
  }
  Kokkos::deep_copy(s.position, x);
  Kokkos::deep_copy(s.mass, m);
  Kokkos::deep_copy(s.density, d);
  Kokkos::deep_copy(s.stress, st);
  return s;
}

/// Host R of every node from the atan2 reference (independent of the device code).
template <int Dim>
std::vector<std::array<Real, 4>> host_reference_R(const Particles<Dim>& s, Real epsilon) {
  const auto st = spsph::test::to_host(s.stress);
  const auto d = spsph::test::to_host(s.density);
  std::vector<std::array<Real, 4>> R(s.n);
  for (int i = 0; i < s.n; ++i) {
    if constexpr (Dim == 1) {
      R[i] = {st(i, 0) > 0 ? -epsilon * st(i, 0) / (d(i) * d(i)) : 0, 0, 0, 0};
    } else {
      Mat2 r;
      reference_r2(st(i, 0), st(i, 1), st(i, 2), d(i), epsilon, r);
      R[i] = {r[0][0], r[0][1], r[1][0], r[1][1]};
    }
  }
  return R;
}

/// O(N^2) host reference of sum_{j != i} m_j f_ij^n (R_i + R_j) . grad_i W_ij.
template <int Dim, class Kernel>
std::vector<std::array<Real, Dim>> brute_force_acceleration(const Particles<Dim>& s,
                                                            const std::vector<std::array<Real, 4>>& R,
                                                            const Kernel& kernel, Real n, Real dx) {
  const auto x = spsph::test::to_host(s.position);
  const auto m = spsph::test::to_host(s.mass);
  const Real w_dx = kernel.value(dx);
  std::vector<std::array<Real, Dim>> acc(s.n);
  for (int i = 0; i < s.n; ++i) {
    acc[i].fill(0);
    for (int j = 0; j < s.n; ++j) {
      if (j == i) continue;
      spsph::Vec<Dim> xij;
      Real r2 = 0;
      for (int d = 0; d < Dim; ++d) {
        xij[d] = x(i, d) - x(j, d);
        r2 += xij[d] * xij[d];
      }
      const Real r = std::sqrt(r2);
      const Real f = kernel.value(r) / w_dx;
      if (f == 0) continue;
      const auto dw = kernel.gradient(xij, r);
      for (int a = 0; a < Dim; ++a)
        for (int b = 0; b < Dim; ++b) acc[i][a] += m(j) * std::pow(f, n) * (R[i][a * 2 + b] + R[j][a * 2 + b]) * dw[b];
    }
  }
  return acc;
}

template <int Dim>
struct KernelRun {
  spsph::ArtificialStressField<Dim, MS> R;
  spsph::VectorField<Dim, MS> acceleration;
  std::vector<std::array<Real, Dim>> base;  // the acceleration before the call
};

/// compute_artificial_stress + add_artificial_stress_acceleration on a list with a 10% skin (pairs
/// with W = 0 in it), onto a random initial acceleration.
template <int Dim, class Kernel>
KernelRun<Dim> run_kernels(const Particles<Dim>& s, const Kernel& kernel, Real epsilon, Real n, spsph::SelfPairs self) {
  Exec exec;
  KernelRun<Dim> run;
  run.R = spsph::ArtificialStressField<Dim, MS>("R", s.n);
  spsph::compute_artificial_stress(exec, s.stress, s.density, epsilon, run.R);
  const auto list = spsph::find_neighbours(exec, s.position, s.position, 1.1 * kernel.support_radius(), self);
  spsph::PairKernelCache<Dim, MS> pairs;
  spsph::update_pair_kernel_cache(exec, list, s.position, s.position, kernel, pairs);
  run.acceleration = spsph::VectorField<Dim, MS>("a", s.n);
  auto a = Kokkos::create_mirror_view(run.acceleration);
  spsph::test::Random rng(11);
  run.base.resize(s.n);
  for (int i = 0; i < s.n; ++i)
    for (int d = 0; d < Dim; ++d) a(i, d) = run.base[i][d] = 10 * (rng.uniform() - 0.5);
  Kokkos::deep_copy(run.acceleration, a);
  spsph::add_artificial_stress_acceleration(exec, list, pairs, kernel, s.mass, run.R, n, s.dx, run.acceleration);
  exec.fence();
  return run;
}

template <int Dim>
void check_against_brute_force(spsph::SelfPairs self) {
  const auto s = make_setup<Dim>(Dim == 1 ? 101 : 202, false);
  const spsph::CubicSplineKernel<Dim> kernel(1.2 * s.dx);
  const Real epsilon = 0.5, n = 2.5;
  const auto run = run_kernels(s, kernel, epsilon, n, self);
  const auto Rref = host_reference_R(s, epsilon);
  // R: the device loop against the atan2 reference.
  const auto R = spsph::test::to_host(run.R);
  Real r_scale = 0;
  for (const auto& r : Rref)
    for (Real v : r) r_scale = std::max(r_scale, std::abs(v));
  ASSERT_GT(r_scale, 0);
  int tensile = 0;
  for (int i = 0; i < s.n; ++i) {
    for (int a = 0; a < Dim; ++a)
      for (int b = 0; b < Dim; ++b) EXPECT_NEAR(R(i, a, b), Rref[i][a * 2 + b], 1e-13 * r_scale) << i;
    tensile += R(i, 0, 0) != 0 || (Dim == 2 && R(i, Dim - 1, Dim - 1) != 0);
  }
  EXPECT_GT(tensile, s.n / 3);
  EXPECT_LT(tensile, s.n);
  // The acceleration added.
  const auto ref = brute_force_acceleration<Dim>(s, Rref, kernel, n, s.dx);
  const auto a = spsph::test::to_host(run.acceleration);
  Real scale = 0;
  for (const auto& v : ref)
    for (Real c : v) scale = std::max(scale, std::abs(c));
  ASSERT_GT(scale, 0);
  for (int i = 0; i < s.n; ++i)
    for (int d = 0; d < Dim; ++d)
      EXPECT_NEAR(a(i, d) - run.base[i][d], ref[i][d], 1e-12 * scale) << "node " << i << " component " << d;
}

TEST(ArtificialStressKernel, MatchesBruteForce2D) { check_against_brute_force<2>(spsph::SelfPairs::Exclude); }
TEST(ArtificialStressKernel, MatchesBruteForce2DWithSelfPairsInList) {
  check_against_brute_force<2>(spsph::SelfPairs::Include);
}
TEST(ArtificialStressKernel, MatchesBruteForce1D) { check_against_brute_force<1>(spsph::SelfPairs::Exclude); }

template <int Dim>
void check_momentum(bool equal_mass) {
  const auto s = make_setup<Dim>(Dim == 1 ? 303 : 404, equal_mass);
  const spsph::WendlandC2Kernel<Dim> kernel(1.2 * s.dx);
  const auto run = run_kernels(s, kernel, 0.3, 2.5, spsph::SelfPairs::Exclude);
  const auto a = spsph::test::to_host(run.acceleration);
  const auto m = spsph::test::to_host(s.mass);
  for (int d = 0; d < Dim; ++d) {
    Real p = 0, p_abs = 0;
    for (int i = 0; i < s.n; ++i) {
      const Real dp = m(i) * (a(i, d) - run.base[i][d]);
      p += dp;
      p_abs += std::abs(dp);
    }
    ASSERT_GT(p_abs, 0);
    EXPECT_LT(std::abs(p), 1e-13 * p_abs) << "component " << d;
  }
}

TEST(ArtificialStressKernel, ConservesMomentum2D) {
  check_momentum<2>(true);
  check_momentum<2>(false);
}
TEST(ArtificialStressKernel, ConservesMomentum1D) {
  check_momentum<1>(true);
  check_momentum<1>(false);
}

/// Two particles on the x axis under tension repel, with magnitude m (R_0 + R_1) f^n |dW/dr|; under
/// compression nothing is added.
TEST(ArtificialStressKernel, TwoParticlesUnderTensionRepel) {
  const Real dx = 0.1, h = 1.2 * dx, n = 2.5, mass = 20;
  const spsph::CubicSplineKernel<2> kernel(h);
  for (const Real separation : {dx, 0.5 * dx}) {
    for (const Real sxx : {1e5, -1e5}) {
      Particles<2> s;
      s.n = 2;
      s.dx = dx;
      s.position = spsph::VectorField<2, MS>("x", 2);
      s.mass = spsph::ScalarField<MS>("m", 2);
      s.density = spsph::ScalarField<MS>("rho", 2);
      s.stress = spsph::ComponentField<4, MS>("stress", 2);
      auto x = Kokkos::create_mirror_view(s.position);
      auto st = Kokkos::create_mirror_view(s.stress);
      x(0, 0) = 0, x(0, 1) = 0, x(1, 0) = separation, x(1, 1) = 0;
      for (int i = 0; i < 2; ++i)
        for (int c = 0; c < 4; ++c) st(i, c) = c == 0 ? sxx : 0;
      Kokkos::deep_copy(s.position, x);
      Kokkos::deep_copy(s.stress, st);
      Kokkos::deep_copy(s.mass, mass);
      Kokkos::deep_copy(s.density, rho);
      const auto run = run_kernels(s, kernel, eps, n, spsph::SelfPairs::Exclude);
      const auto a = spsph::test::to_host(run.acceleration);
      const Real f = kernel.value(separation) / kernel.value(dx);
      const Real rxx = sxx > 0 ? -eps * sxx / (rho * rho) : 0;
      const Real expected = mass * 2 * rxx * std::pow(f, n) * (-kernel.derivative(separation));  // on node 0
      const Real da0 = a(0, 0) - run.base[0][0], da1 = a(1, 0) - run.base[1][0];
      EXPECT_NEAR(da0, expected, 1e-12 * std::abs(expected) + 1e-300) << separation << " " << sxx;
      EXPECT_NEAR(da1, -expected, 1e-12 * std::abs(expected) + 1e-300);
      EXPECT_NEAR(a(0, 1), run.base[0][1], 1e-15);
      if (sxx > 0) {
        EXPECT_LT(da0, 0);  // node 0 pushed away from node 1 (at +x)
        EXPECT_GT(da1, 0);
      } else {
        EXPECT_EQ(da0, 0.0);
        EXPECT_EQ(da1, 0.0);
      }
    }
  }
}

TEST(ArtificialStressKernel, KernelRatioPowerMatchesPow) {
  // Whole and half-whole exponents by squaring, others by pow: all within a few ulp of std::pow.
  for (const double n : {0.5, 1.0, 2.0, 2.5, 3.0, 4.0, 7.5, 2.3, 0.1}) {
    const spsph::KernelRatioPower power(n);
    for (const double f : {1.0, 0.999, 0.5, 0.1234567, 1e-3, 1e-12}) {
      const double expected = std::pow(f, n);
      EXPECT_NEAR(power(f), expected, 8 * std::numeric_limits<double>::epsilon() * expected) << "n " << n << " f " << f;
    }
  }
}

TEST(ArtificialStressKernel, RejectsBadParameters) {
  const auto s = make_setup<2>(5, true);
  const spsph::CubicSplineKernel<2> kernel(1.2 * s.dx);
  Exec exec;
  spsph::ArtificialStressField<2, MS> R("R", s.n);
  spsph::compute_artificial_stress(exec, s.stress, s.density, 0.5, R);
  const auto list = spsph::find_neighbours(exec, s.position, s.position, kernel.support_radius());
  spsph::PairKernelCache<2, MS> pairs;
  spsph::update_pair_kernel_cache(exec, list, s.position, s.position, kernel, pairs);
  spsph::VectorField<2, MS> acc("a", s.n);
  EXPECT_THROW(spsph::add_artificial_stress_acceleration(exec, list, pairs, kernel, s.mass, R, 0.0, s.dx, acc),
               std::invalid_argument);
  EXPECT_THROW(spsph::add_artificial_stress_acceleration(exec, list, pairs, kernel, s.mass, R, 2.5,
                                                         kernel.support_radius(), acc),
               std::invalid_argument);
  EXPECT_THROW(spsph::add_artificial_stress_acceleration(exec, list, pairs, kernel, s.mass, R, 2.5, 0.0, acc),
               std::invalid_argument);
  spsph::ComponentField<3, MS> wrong("wrong", s.n);  // a 1D stress layout for a 2D R
  EXPECT_THROW(spsph::compute_artificial_stress(exec, wrong, s.density, 0.5, R), std::invalid_argument);
}

}  // namespace
