// The soil-water coupling terms (thesis Sections 8.4.3, 8.4.7): the drag coefficient against the
// closed form of Eq. (8.25), the drag laws, the pore-pressure gradient against O(N^2) brute force
// and against the exact gradient of a linear pressure (CSPM-corrected also at a free surface), and
// the direction of the buoyancy the printed sign gets wrong.

#include "TestCommon.hpp"

#include <spsph/core/Lattice.hpp>
#include <spsph/core/SmoothingKernel.hpp>
#include <spsph/kernels/CspmCorrection.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/PairKernelCache.hpp>
#include <spsph/kernels/SoilWaterCoupling.hpp>

#include <algorithm>
#include <cmath>
#include <random>

namespace {

using spsph::Real;

spsph::DragParameters debris_drag(spsph::DragLaw law) {
  spsph::DragParameters d;  // the debris flow's grit and water (Table 8.2), U_t and Re_p for a test
  d.law = law;
  d.grain_density = 1851;
  d.water_density = 997;
  d.gravity = 9.8;
  d.terminal_velocity = 0.05;
  d.particle_reynolds = 10;
  return d;
}

TEST(Drag, CoefficientIsTheClosedFormOfEquation825) {
  const auto d = debris_drag(spsph::DragLaw::Linear);
  for (Real phi_s : {0.1, 0.44, 0.68, 0.9}) {
    const Real phi_w = 1 - phi_s;
    // C_D = 180 g rho_s (rho_s - rho_f) phi_s^4 / (rho_f U_t Re_p phi_w^2) (spec 1.11, algebra)
    const Real closed = 180 * d.gravity * d.grain_density * (d.grain_density - d.water_density) * std::pow(phi_s, 4) /
                        (d.water_density * d.terminal_velocity * d.particle_reynolds * phi_w * phi_w);
    EXPECT_NEAR(d.coefficient(phi_s), closed, 1e-9 * closed) << "phi_s = " << phi_s;
  }
  EXPECT_EQ(d.coefficient(0), 0.0);  // no soil, no drag
  // phi_w -> 0: bounded by min_water_fraction instead of growing without limit
  EXPECT_TRUE(std::isfinite(d.coefficient(1.0)));
  const Real phi_s = 0.999, w = d.min_water_fraction;  // phi_w = 0.001 is replaced by the floor
  const Real floored = 180 * d.gravity * d.grain_density * (d.grain_density - d.water_density) * std::pow(phi_s, 4) /
                       (d.water_density * d.terminal_velocity * d.particle_reynolds * w * w);
  EXPECT_NEAR(d.coefficient(phi_s), floored, 1e-9 * floored);
}

TEST(Drag, LawsScaleLinearlyOrQuadraticallyWithTheSlipVelocity) {
  const Real phi_s = 0.6;
  for (auto law : {spsph::DragLaw::Linear, spsph::DragLaw::Quadratic}) {
    const auto d = debris_drag(law);
    const Real du1[2] = {0.3, -0.4}, du2[2] = {0.6, -0.8};  // |du| = 0.5, 1
    Real r1[2], r2[2];
    d.force<2>(phi_s, du1, r1);
    d.force<2>(phi_s, du2, r2);
    const Real ratio = law == spsph::DragLaw::Linear ? 2 : 4;
    for (int c = 0; c < 2; ++c) {
      EXPECT_NEAR(r2[c], ratio * r1[c], 1e-12 * std::abs(r2[c]));
      EXPECT_GT(r1[c] * du1[c], 0.0);  // along u_w - u_s: it drags the soil with the water
    }
    EXPECT_NEAR(std::hypot(r1[0], r1[1]), d.coefficient(phi_s) * (law == spsph::DragLaw::Linear ? 0.5 : 0.25),
                1e-9 * d.coefficient(phi_s));
  }
  Real r[2];
  const Real du[2] = {1, 1};
  debris_drag(spsph::DragLaw::None).force<2>(phi_s, du, r);
  EXPECT_EQ(r[0], 0.0);
  EXPECT_EQ(r[1], 0.0);
}

// add_drag on each phase (Eqs. (8.51)-(8.54)): water flowing past soil at rest drags the soil along
// (+R / rho^(s)) and is slowed by it (-R / rho^(w)), each phase with the other's velocity at its nodes.
TEST(Drag, PullsTheSoilWithTheWaterAndSlowsTheWater) {
  using HS = Kokkos::HostSpace;
  const auto d = debris_drag(spsph::DragLaw::Linear);
  const Real phi_s = 0.6, u_w[2] = {0.02, -0.01};
  spsph::VectorField<2, HS> soil_u("u_s", 1), water_u("u_w", 1), soil_acc("a_s", 1), water_acc("a_w", 1);
  spsph::ScalarField<HS> fraction("phi_s", 1), soil_rho("rho_s", 1), water_rho("rho_w", 1);
  fraction(0) = phi_s;
  soil_rho(0) = phi_s * d.grain_density;
  water_rho(0) = (1 - phi_s) * d.water_density;
  for (int c = 0; c < 2; ++c) water_u(0, c) = u_w[c];  // soil at rest
  spsph::add_drag(Kokkos::DefaultHostExecutionSpace(), d, true, soil_u, water_u, fraction, soil_rho, soil_acc);
  spsph::add_drag(Kokkos::DefaultHostExecutionSpace(), d, false, water_u, soil_u, fraction, water_rho, water_acc);
  const Real c_d = d.coefficient(phi_s);
  for (int c = 0; c < 2; ++c) {
    EXPECT_NEAR(soil_acc(0, c), c_d * u_w[c] / soil_rho(0), 1e-12 * c_d) << c;
    EXPECT_NEAR(water_acc(0, c), -c_d * u_w[c] / water_rho(0), 1e-12 * c_d) << c;
    EXPECT_GT(soil_acc(0, c) * u_w[c], 0.0);   // with the water
    EXPECT_LT(water_acc(0, c) * u_w[c], 0.0);  // against its own motion
  }
}

template <class B>
class PorePressureTest : public ::testing::Test {
 protected:
  using Memory = typename B::memory_space;
  using Exec = typename B::exec_space;
};
using Backends2D = spsph::test::BackendsInDims<2>;
TYPED_TEST_SUITE(PorePressureTest, Backends2D, spsph::test::BackendName);

TYPED_TEST(PorePressureTest, GradientMatchesBruteForceAndPushesTheSoilUpAHydrostaticPressure) {
  using MS = typename TestFixture::Memory;
  typename TestFixture::Exec exec;
  const Real dx = 0.1, rho = 1820, phi_s = 0.7, rho_w = 1000, g = 9.81;
  spsph::LatticeBlock<2> b;
  b.count[0] = b.count[1] = 16;
  b.spacing = dx;
  b.density = rho;
  auto soil = spsph::make_lattice_nodes<2, MS>(b);
  spsph::jitter_positions(soil.position, 0.1 * dx, 5);
  const spsph::CubicSplineKernel<2> kernel(1.2 * dx);
  const auto list = spsph::find_neighbours(exec, soil.position, soil.position, kernel.support_radius());
  spsph::PairKernelCache<2, MS> pairs;
  spsph::update_pair_kernel_cache(exec, list, soil.position, soil.position, kernel, pairs);
  const std::size_t n = soil.size();
  spsph::ScalarField<MS> fraction("phi_s", n), pressure("p", n);
  Kokkos::deep_copy(fraction, phi_s);
  // A hydrostatic pore pressure under a surface at y = 3 m, plus random noise for the brute force
  const auto x = spsph::test::to_host(soil.position);
  auto p_h = Kokkos::create_mirror_view(pressure);
  for (std::size_t i = 0; i < n; ++i) p_h(i) = rho_w * g * (3 - x(i, 1));
  Kokkos::deep_copy(pressure, p_h);
  spsph::TensorField<2, MS> cspm("cspm", n), none;
  spsph::compute_cspm_correction(exec, list, soil.position, soil.position, soil.mass, soil.density, kernel, cspm);
  spsph::VectorField<2, MS> acc("acc", n), acc_cspm("acc_cspm", n);
  spsph::add_pore_pressure_gradient(exec, list, pairs, soil.mass, soil.density, fraction, pressure, none, acc);
  spsph::add_pore_pressure_gradient(exec, list, pairs, soil.mass, soil.density, fraction, pressure, cspm, acc_cspm);
  const auto a = spsph::test::to_host(acc), ac = spsph::test::to_host(acc_cspm);
  // -(phi_s / rho) dp/dy = +phi_s rho_w g / rho upwards: buoyancy (the printed sign pushes down)
  const Real buoyancy = phi_s * rho_w * g / rho;
  int interior = 0;
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_NEAR(ac(i, 1), buoyancy, 1e-9 * buoyancy) << "CSPM-corrected, node " << i;
    EXPECT_NEAR(ac(i, 0), 0.0, 1e-9 * buoyancy) << "CSPM-corrected, node " << i;
    const bool inside = x(i, 0) > 3 * dx && x(i, 0) < 12 * dx && x(i, 1) > 3 * dx && x(i, 1) < 12 * dx;
    if (!inside) continue;
    ++interior;
    EXPECT_NEAR(a(i, 1) / buoyancy, 1.0, 0.15) << "node " << i;  // uncorrected, 10 % jitter
  }
  EXPECT_GT(interior, 50);
  // At the top row the uncorrected one-sided sum gives about half: what pore_pressure_cspm fixes
  Real top = 0;
  int top_count = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (x(i, 1) > 14.5 * dx && x(i, 0) > 3 * dx && x(i, 0) < 12 * dx) top += a(i, 1) / buoyancy, ++top_count;
  ASSERT_GT(top_count, 5);
  EXPECT_LT(top / top_count, 0.8);
  EXPECT_GT(top / top_count, 0.3);

  // Brute force for random pressures: -phi_s sum_k m_k (p_k - p_i) / (rho_i rho_k) grad_i W_ik
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<Real> unit(0, 1e4);
  for (std::size_t i = 0; i < n; ++i) p_h(i) = unit(rng);
  Kokkos::deep_copy(pressure, p_h);
  Kokkos::deep_copy(acc, 0.0);
  spsph::add_pore_pressure_gradient(exec, list, pairs, soil.mass, soil.density, fraction, pressure, none, acc);
  const auto a2 = spsph::test::to_host(acc);
  const auto m = spsph::test::to_host(soil.mass);
  for (std::size_t i = 0; i < n; ++i) {
    Real ref[2] = {};
    for (std::size_t k = 0; k < n; ++k) {
      spsph::Vec<2> xik{x(i, 0) - x(k, 0), x(i, 1) - x(k, 1)};
      const Real r = std::hypot(xik[0], xik[1]);
      if (r == 0 || r >= kernel.support_radius()) continue;
      const auto dw = kernel.gradient(xik, r);
      for (int c = 0; c < 2; ++c) ref[c] -= phi_s * m(k) * (p_h(k) - p_h(i)) / (rho * rho) * dw[c];
    }
    for (int c = 0; c < 2; ++c) ASSERT_NEAR(a2(i, c), ref[c], 1e-10 * (1 + std::abs(ref[c]))) << "node " << i;
  }
}

}  // namespace

// The pore-pressure CSPM keeps the corrections of full and truncated supports (gain <= 4: a corner
// of the lattice, a quarter support) and replaces those of nearly isolated nodes by the identity.
TYPED_TEST(PorePressureTest, CorrectionOfNearlyIsolatedNodesFallsBackToThePlainGradient) {
  using MS = typename TestFixture::Memory;
  typename TestFixture::Exec exec;
  const Real dx = 0.1;
  spsph::LatticeBlock<2> b;
  b.count[0] = b.count[1] = 8;
  b.spacing = dx;
  b.density = 1000;
  auto lattice = spsph::make_lattice_nodes<2, MS>(b);
  // Three stray nodes far from the lattice: two neighbours each fill a sliver of the support.
  const Real stray_x[3] = {2.0, 2.06, 2.02}, stray_y[3] = {2.0, 2.0, 2.03};
  const std::size_t n = lattice.size() + 3;
  spsph::NodeSet<2, MS> nodes(n);
  {
    auto x = Kokkos::create_mirror_view(nodes.position);
    auto m = Kokkos::create_mirror_view(nodes.mass);
    auto rho = Kokkos::create_mirror_view(nodes.density);
    const auto xl = spsph::test::to_host(lattice.position);
    for (std::size_t i = 0; i < n; ++i) {
      const bool stray = i >= lattice.size();
      x(i, 0) = stray ? stray_x[i - lattice.size()] : xl(i, 0);
      x(i, 1) = stray ? stray_y[i - lattice.size()] : xl(i, 1);
      m(i) = 1000 * dx * dx;
      rho(i) = 1000;
    }
    Kokkos::deep_copy(nodes.position, x);
    Kokkos::deep_copy(nodes.mass, m);
    Kokkos::deep_copy(nodes.density, rho);
  }
  const spsph::CubicSplineKernel<2> kernel(1.2 * dx);
  const auto list = spsph::find_neighbours(exec, nodes.position, nodes.position, kernel.support_radius());
  spsph::TensorField<2, MS> cspm("cspm", n);
  spsph::compute_cspm_correction(exec, list, nodes.position, nodes.position, nodes.mass, nodes.density, kernel, cspm);
  // A copy: on a host backend to_host returns the View itself, which the limit then changes.
  const auto device_before = spsph::test::to_host(cspm);
  Kokkos::View<Real* [2][2], Kokkos::HostSpace> before("before", n);
  Kokkos::deep_copy(before, device_before);
  spsph::limit_cspm_correction(exec, cspm, Real(4));
  const auto after = spsph::test::to_host(cspm);
  for (std::size_t i = 0; i < n; ++i) {
    Real gain = 0;
    for (int r = 0; r < 2; ++r) gain = std::max(gain, std::abs(before(i, r, 0)) + std::abs(before(i, r, 1)));
    if (i < lattice.size()) {
      EXPECT_LE(gain, 4.0) << "lattice node " << i << ": a full or truncated support";
      for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 2; ++c) EXPECT_EQ(after(i, r, c), before(i, r, c)) << "node " << i;
    } else {
      EXPECT_GT(gain, 4.0) << "stray node " << i;
      for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 2; ++c) EXPECT_EQ(after(i, r, c), r == c ? 1.0 : 0.0) << "stray node " << i;
    }
  }
}
