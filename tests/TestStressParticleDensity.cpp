// The continuity density of a Stress-Particle SPH phase (kernels/StressParticleDensity.hpp): the
// node density rate against O(N^2) brute force, its sign and size for a uniform compression, the
// wall hook; the stress-points' density (owner's, or interpolated); and, through the solver, the
// density the nodes evolve against the volumetric strain the stress-points' elastic stress implies
// (two discretisations of the same velocity field: the node -> node divergence and the stress-point
// velocity gradient).

#include "TestCommon.hpp"

#include <spsph/core/Lattice.hpp>
#include <spsph/core/SmoothingKernel.hpp>
#include <spsph/core/StressPointLayout.hpp>
#include <spsph/core/materials/LinearElastic.hpp>
#include <spsph/kernels/BoundaryPolicy.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/PairKernelCache.hpp>
#include <spsph/kernels/ShepardInterpolation.hpp>
#include <spsph/kernels/SlicedPairCache.hpp>
#include <spsph/kernels/StressParticleDensity.hpp>
#include <spsph/solver/StressParticleSolver.hpp>

#include <cmath>
#include <random>

namespace {

using spsph::Real;

template <class B>
class StressParticleDensityTest : public ::testing::Test {};
TYPED_TEST_SUITE(StressParticleDensityTest, spsph::test::BackendsAndDims, spsph::test::BackendName);

/// A wall that adds a fixed velocity divergence to every target: checks the hook is summed in.
template <int Dim>
struct UniformDivergenceWall {
  Real divergence = 0;
  KOKKOS_INLINE_FUNCTION void point_velocity_gradient(int, const Real (&)[Dim], Real (&grad)[Dim][Dim]) const {
    for (int d = 0; d < Dim; ++d) grad[d][d] += divergence / Dim;
  }
};

TYPED_TEST(StressParticleDensityTest, NodeRateMatchesBruteForceAndCompressionRaisesTheDensity) {
  constexpr int Dim = TypeParam::dim;
  using MS = typename TypeParam::memory_space;
  typename TypeParam::exec_space exec;
  const Real dx = 0.1, rho0 = 1500;
  spsph::LatticeBlock<Dim> b;
  for (int d = 0; d < Dim; ++d) b.count[d] = Dim == 3 ? 7 : 12;
  b.spacing = dx;
  b.density = rho0;
  auto nodes = spsph::make_lattice_nodes<Dim, MS>(b);
  const std::size_t n = nodes.size();
  const spsph::CubicSplineKernel<Dim> kernel(1.2 * dx);
  const auto list = spsph::find_neighbours(exec, nodes.position, nodes.position, kernel.support_radius());
  spsph::PairKernelCache<Dim, MS> pairs;
  spsph::update_pair_kernel_cache(exec, list, nodes.position, nodes.position, kernel, pairs);
  const auto x = spsph::test::to_host(nodes.position);
  const auto m = spsph::test::to_host(nodes.mass);
  spsph::ScalarField<MS> rate("rate", n);

  // A uniform compression u = -e (x - c): div u = -Dim e, so d rho / dt = +Dim e rho (interior).
  const Real e = 0.3;
  auto u = Kokkos::create_mirror_view(nodes.velocity);
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < Dim; ++d) u(i, d) = -e * (x(i, d) - 0.5);
  Kokkos::deep_copy(nodes.velocity, u);
  spsph::node_continuity_density_rate(exec, list, pairs, nodes.velocity, nodes.mass, nodes.density,
                                      spsph::NoBoundary<Dim>{}, rate);
  auto r = spsph::test::to_host(rate);
  const Real expected = Dim * e * rho0;
  int interior = 0;
  for (std::size_t i = 0; i < n; ++i) {
    bool inside = true;
    for (int d = 0; d < Dim; ++d) inside = inside && x(i, d) > 2.5 * dx && x(i, d) < (b.count[d] - 3.5) * dx;
    if (!inside) continue;
    ++interior;
    // The lattice sum sum_k V_k (x_k - x_i) (x) grad W_ik is I to within the kernel's lattice
    // error (cubic spline, h = 1.2 dx; measured +2.2 % in 1D, under 1 % in 2D, -1.8 % in 3D).
    EXPECT_NEAR(r(i) / expected, 1.0, 0.03) << "node " << i;
  }
  EXPECT_GT(interior, 0);

  // Random velocities and densities: the brute-force sum over all pairs
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<Real> unit(-1, 1);
  auto rho = Kokkos::create_mirror_view(nodes.density);
  for (std::size_t i = 0; i < n; ++i) {
    rho(i) = rho0 * (1 + 0.1 * unit(rng));
    for (int d = 0; d < Dim; ++d) u(i, d) = unit(rng);
  }
  Kokkos::deep_copy(nodes.velocity, u);
  Kokkos::deep_copy(nodes.density, rho);
  const Real wall_divergence = 0.25;
  spsph::node_continuity_density_rate(exec, list, pairs, nodes.velocity, nodes.mass, nodes.density,
                                      UniformDivergenceWall<Dim>{wall_divergence}, rate);
  r = spsph::test::to_host(rate);
  for (std::size_t i = 0; i < n; ++i) {
    Real divergence = wall_divergence;
    for (std::size_t k = 0; k < n; ++k) {
      spsph::Vec<Dim> xik;
      Real r2 = 0;
      for (int d = 0; d < Dim; ++d) xik[d] = x(i, d) - x(k, d), r2 += xik[d] * xik[d];
      const Real dist = std::sqrt(r2);
      if (dist == 0 || dist >= kernel.support_radius()) continue;
      const auto dw = kernel.gradient(xik, dist);
      for (int d = 0; d < Dim; ++d) divergence += m(k) / rho(k) * (u(k, d) - u(i, d)) * dw[d];
    }
    const Real ref = -rho(i) * divergence;
    ASSERT_NEAR(r(i), ref, 1e-10 * (1 + std::abs(ref))) << "node " << i;
  }
  // Over a SlicedPairCache of the same list (the phase's cache where the build has SIMD lanes):
  // the same pairs in the same order, so bitwise the same rates.
  spsph::SlicedPairCache<Dim, MS> sliced;
  spsph::update_sliced_pair_cache(exec, list, nodes.position, nodes.position, kernel, sliced);
  spsph::ScalarField<MS> rate_sliced("rate_sliced", n);
  spsph::node_continuity_density_rate(exec, list, sliced, nodes.velocity, nodes.mass, nodes.density,
                                      UniformDivergenceWall<Dim>{wall_divergence}, rate_sliced);
  const auto rs = spsph::test::to_host(rate_sliced);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < n; ++i) differ += rs(i) != r(i) || std::signbit(rs(i)) != std::signbit(r(i));
  EXPECT_EQ(differ, 0u);
}

TYPED_TEST(StressParticleDensityTest, StressPointsTakeTheirOwnersOrTheInterpolatedDensity) {
  constexpr int Dim = TypeParam::dim;
  using MS = typename TypeParam::memory_space;
  typename TypeParam::exec_space exec;
  const Real dx = 0.1;
  spsph::LatticeBlock<Dim> b;
  for (int d = 0; d < Dim; ++d) b.count[d] = 6;
  b.spacing = dx;
  b.density = 1000;
  auto nodes = spsph::make_lattice_nodes<Dim, MS>(b);
  const std::size_t n = nodes.size();
  const auto x = spsph::test::to_host(nodes.position);
  auto rho = Kokkos::create_mirror_view(nodes.density);
  for (std::size_t i = 0; i < n; ++i) rho(i) = 1000 + 100 * x(i, 0) + (Dim > 1 ? 30 * x(i, Dim - 1) : 0);
  Kokkos::deep_copy(nodes.density, rho);
  const spsph::CubicSplineKernel<Dim> kernel(1.2 * dx);

  // Points near the nodes, every other one owned by node j % n, the others not (inside)
  const std::size_t np = 2 * n;
  spsph::VectorField<Dim, MS> point_position("points", np);
  spsph::IndexField<MS> owner("owner", np);
  auto xp = Kokkos::create_mirror_view(point_position);
  auto own = Kokkos::create_mirror_view(owner);
  for (std::size_t j = 0; j < np; ++j) {
    const std::size_t i = j / 2;
    for (int d = 0; d < Dim; ++d) xp(j, d) = x(i, d) + (d == 0 ? 0.3 * dx : 0.2 * dx);
    own(j) = j % 2 == 0 ? static_cast<int>((7 * i) % n) : -1;  // any node may own, not just the nearest
  }
  Kokkos::deep_copy(point_position, xp);
  Kokkos::deep_copy(owner, own);
  const auto to_nodes = spsph::find_neighbours(exec, point_position, nodes.position, kernel.support_radius());
  spsph::InterpolationWeights<MS> phi;
  spsph::compute_interpolation_weights(exec, spsph::InterpolationMethod::Shepard, to_nodes, point_position,
                                       nodes.position, nodes.mass, nodes.density, kernel, phi);
  spsph::ScalarField<MS> point_density("rho_sp", np);
  spsph::stress_point_density_from_nodes(exec, to_nodes, phi, owner, nodes.density, point_density);
  const auto got = spsph::test::to_host(point_density);
  const auto m = spsph::test::to_host(nodes.mass);
  for (std::size_t j = 0; j < np; ++j) {
    if (own(j) >= 0) {
      EXPECT_EQ(got(j), rho(own(j))) << "owned stress-point " << j;
      continue;
    }
    Real num = 0, den = 0;  // Shepard: sum V_k W_jk rho_k / sum V_k W_jk
    for (std::size_t k = 0; k < n; ++k) {
      Real r2 = 0;
      for (int d = 0; d < Dim; ++d) r2 += (xp(j, d) - x(k, d)) * (xp(j, d) - x(k, d));
      const Real w = std::sqrt(r2) < kernel.support_radius() ? kernel.value(std::sqrt(r2)) : 0;
      num += m(k) / rho(k) * w * rho(k);
      den += m(k) / rho(k) * w;
    }
    ASSERT_GT(den, 0);
    EXPECT_NEAR(got(j), num / den, 1e-10 * num / den) << "inside stress-point " << j;
  }
}

// Through the solver: an elastic square squeezed by an initial velocity u = -e (x - c) (2D plane
// strain, outside IIB and inside SP2, moving nodes). While the free faces' unloading waves have
// not reached the centre, the nodes' continuity density and the stress-points' stress measure
// the same volumetric strain, each by its own discretisation: rho / rho_0 = exp(-eps_v) (measured
// within 0.3 %; asserted within 1 %) with
// eps_v = (s_xx + s_yy) / (2 (lambda + G)) from Hooke's law in plane strain.
class StressParticleContinuityDensity : public ::testing::TestWithParam<bool> {};

TEST_P(StressParticleContinuityDensity, NodesDensityMatchesTheStressPointsVolumetricStrain) {
  using Exec = spsph::DefaultExecSpace;
  using MS = Exec::memory_space;
  const bool inside = GetParam();
  const Real dx = 0.02, rho0 = 2000, e = 0.5;
  spsph::LatticeBlock<2> b;
  b.count = {30, 30};
  b.spacing = dx;
  b.density = rho0;
  auto nodes = spsph::make_lattice_nodes<2, MS>(b);
  const std::size_t n = nodes.size();
  const Real centre = 0.5 * (b.count[0] - 1) * dx;
  const auto x0 = spsph::test::to_host(nodes.position);
  auto u = Kokkos::create_mirror_view(nodes.velocity);
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < 2; ++d) u(i, d) = -e * (x0(i, d) - centre);
  Kokkos::deep_copy(nodes.velocity, u);
  spsph::LinearElastic material;
  material.young_modulus = 1e7;
  material.poisson_ratio = 0.3;
  spsph::StressParticleSettings<2> settings;
  settings.smoothing_length = 1.2 * dx;
  settings.lattice_spacing = dx;
  settings.update_positions = true;
  settings.continuity_density = true;
  const Real c = std::sqrt(material.young_modulus / rho0);
  settings.dt = 0.2 * dx / c;
  spsph::StressPointSet<2, MS> points;
  if (inside) {
    settings.point_motion = spsph::StressPointMotion::InterpolatedVelocity;
    points = spsph::make_inside_stress_points<2, MS>(b, spsph::InsideConfiguration::SP2);
  } else {
    settings.point_motion = spsph::StressPointMotion::FollowNode;
    points = spsph::make_outside_stress_points<2, MS>(nodes, dx, spsph::OutsideConfiguration::IIB);
  }
  using Solver = spsph::StressParticleSolver<2, spsph::LinearElastic, spsph::CubicSplineKernel<2>, Exec>;
  Solver solver(nodes, points, material, spsph::CubicSplineKernel<2>(settings.smoothing_length), settings,
                spsph::NodeConstraints<2, MS>());
  // The unloading wave from the faces travels c t: stop while it is 6 dx short of the centre
  const int steps = static_cast<int>((centre - 8 * dx) / c / settings.dt);
  ASSERT_GT(steps, 20);
  for (int s = 0; s < steps; ++s) solver.step();
  solver.refresh_interpolated_fields();
  const auto rho = spsph::test::to_host(solver.nodes().density);
  const auto sigma = spsph::test::to_host(solver.node_stress());
  const auto xs = spsph::test::to_host(solver.nodes().position);
  const Real modulus = 2 * (material.lame_lambda() + material.shear_modulus());
  using L = spsph::StressLayout<2>;
  int compared = 0;
  Real strain_sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::abs(x0(i, 0) - centre) > 3 * dx || std::abs(x0(i, 1) - centre) > 3 * dx) continue;
    ++compared;
    const Real eps_v = (sigma(i, L::xx) + sigma(i, L::yy)) / modulus;  // < 0: compressed
    strain_sum += eps_v;
    EXPECT_GT(rho(i), rho0) << "node " << i << ": compression raises the density";
    EXPECT_NEAR(std::log(rho(i) / rho0), -eps_v, 0.01 * std::abs(eps_v)) << "node " << i;
    EXPECT_LT(std::abs(xs(i, 0) - centre), std::abs(x0(i, 0) - centre) + 1e-12);
  }
  ASSERT_GT(compared, 20);
  // The strain reached is of the order e t (not a trivially small one)
  EXPECT_LT(strain_sum / compared, -0.5 * 2 * e * steps * settings.dt);
  // Stress-points carry their nodes' density (outside) or the interpolated one (inside)
  const auto rho_sp = spsph::test::to_host(solver.stress_points().density);
  Real lo = 1e300, hi = 0;
  for (std::size_t j = 0; j < rho_sp.extent(0); ++j) lo = std::min(lo, rho_sp(j)), hi = std::max(hi, rho_sp(j));
  EXPECT_GT(hi, rho0 * (1 + 0.5 * std::abs(strain_sum / compared)));
  EXPECT_GT(lo, 0.9 * rho0);
}

INSTANTIATE_TEST_SUITE_P(Approaches, StressParticleContinuityDensity, ::testing::Values(false, true),
                         [](const auto& p) { return p.param ? "InsideSp2" : "OutsideIib"; });

}  // namespace
