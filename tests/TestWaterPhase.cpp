// The water phase (thesis Chapter 8): Tait's equation of state against its formulas, the water rate
// kernels against O(N^2) brute force (jittered particles, varying phi_w, AV, density diffusion,
// dummy nodes), and the physics the printed signs get wrong: compression must raise the density,
// and the pressure forces between water nodes must conserve momentum.

#include "TestCommon.hpp"

#include <spsph/core/Lattice.hpp>
#include <spsph/core/SmoothingKernel.hpp>
#include <spsph/core/materials/TaitHydrostaticDensity.hpp>
#include <spsph/core/materials/TaitWater.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/PairKernelCache.hpp>
#include <spsph/kernels/WaterRates.hpp>

#include <cmath>
#include <random>

namespace {

using spsph::Real;

spsph::TaitWater water_60() {
  spsph::TaitWater w;
  w.reference_density = 1000;
  w.sound_speed = 60;
  w.exponent = 7;
  return w;
}

TEST(TaitWater, PressureSoundSpeedAndInverseFollowEquations849And850) {
  const auto w = water_60();
  EXPECT_DOUBLE_EQ(w.stiffness(), 60.0 * 60.0 * 1000.0 / 7.0);  // B = c0^2 rho_w0 / gamma (L2820)
  EXPECT_DOUBLE_EQ(w.pressure(1000), 0.0);
  EXPECT_NEAR(w.pressure(1010), w.stiffness() * (std::pow(1.01, 7) - 1), 1e-9);
  EXPECT_LT(w.pressure(990), 0.0);  // tension below rho_w0
  for (Real rho : {990.0, 1000.0, 1003.0, 1020.0}) {
    // c^2 = dp/drho, by a central difference
    const Real d = 1e-4, dpdrho = (w.pressure(rho + d) - w.pressure(rho - d)) / (2 * d);
    EXPECT_NEAR(w.local_sound_speed(rho), std::sqrt(dpdrho), 1e-6 * w.sound_speed);
    EXPECT_NEAR(w.density_at(w.pressure(rho)), rho, 1e-9 * rho);
  }
  EXPECT_DOUBLE_EQ(w.local_sound_speed(1000), 60.0);
  // 1 % density change at c0 = 10 u_max: p ~ rho c0^2 / 100 (why c0 is ~10x the flow speed, L2812)
  EXPECT_NEAR(w.pressure(1010) / (1000 * 60.0 * 60.0 * 0.01), 1.0, 0.04);
  spsph::TaitWater bad = w;
  bad.sound_speed = 0;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

// p_w / B = (rho_w / rho_w0)^gamma - 1 against long double (x86: 64-bit mantissa): by squaring for
// integer exponents, within a few roundings of the value itself (pow's 1 - 1 cancellation is gone);
// pow for the others, within its cancellation (gamma x 1e-16 absolute, the rounded ratio).
TEST(TaitWater, PressureFactorMatchesLongDoubleWithoutCancellation) {
  for (const Real gamma : {1.0, 2.0, 3.0, 7.0, 8.0, 64.0, 65.0, 7.5, 1.4}) {
    auto w = water_60();
    w.exponent = gamma;
    const bool integer = gamma == std::floor(gamma) && gamma <= 64;  // 65: pow
    for (Real delta = 1e-9; delta < 0.05; delta *= 1.9)
      for (const Real sign : {1.0, -1.0}) {
        const Real rho = w.reference_density + sign * delta * w.reference_density;
        const long double delta_exact = (static_cast<long double>(rho) - w.reference_density) / w.reference_density;
        const long double exact = std::expm1l(gamma * std::log1pl(delta_exact));
        const Real got = w.density_ratio_power_minus_one(rho);
        const long double tolerance = integer ? 1e-15L * std::abs(exact) : 1e-15L * gamma;
        ASSERT_LE(std::abs(static_cast<long double>(got) - exact), tolerance) << "gamma " << gamma << " rho " << rho;
        ASSERT_EQ(w.pressure(rho), w.stiffness() * got);
      }
  }
  EXPECT_EQ(water_60().density_ratio_power_minus_one(1000), 0.0);
}

// The series of TaitHydrostaticDensity against (1 + x)^(1/gamma) - 1 in long double (x86: 64-bit
// mantissa) by expm1l / log1pl, across the series' range and the fallback beyond it (and at both
// limits), for several exponents: within a few double roundings everywhere. A wrong coefficient
// a_2 .. a_7 shows (as |x|^(k-1) near the limits); a_8 is below rounding wherever it is used, by
// design.
TEST(TaitHydrostaticDensity, SeriesAndFallbackMatchLongDoubleToRounding) {
  for (const Real gamma : {1.0, 1.4, 7.0, 7.5}) {
    auto w = water_60();
    w.exponent = gamma;
    const auto hydrostatic = spsph::TaitHydrostaticDensity::of(w);
    int checked = 0;
    std::vector<Real> magnitudes;
    for (Real magnitude = 1e-10; magnitude < 0.6; magnitude *= 1.37) magnitudes.push_back(magnitude);
    for (const Real limit :
         {spsph::TaitHydrostaticDensity::kShortSeriesLimit, spsph::TaitHydrostaticDensity::kSeriesLimit})
      for (const Real f : {0.999, 1.0, 1.001}) magnitudes.push_back(f * limit);
    for (const Real magnitude : magnitudes)
      for (const Real x : {magnitude, -magnitude}) {
        const long double exact = std::expm1l(std::log1pl(static_cast<long double>(x)) / gamma);
        const Real got = hydrostatic.relative_density_minus_one(x);
        ASSERT_LE(std::abs(static_cast<long double>(got) - exact), 1e-15L * std::abs(exact))
            << "gamma " << gamma << " x " << x;
        ++checked;
      }
    EXPECT_GT(checked, 100);
  }
}

// rho^H is the density that the hydrostatic pressure rho_w0 |g| dz of a column dz deep puts on top of
// rho_w0 (Eq. (8.49) inverted by TaitWater::density_at), for b below a (x_ab = (0, dz), g = (0, -|g|)),
// and the opposite sign for b above a; a gravity along the x-axis gives nothing for a vertical pair.
TEST(TaitHydrostaticDensity, EqualsTheInvertedEquationOfStateOfAHydrostaticColumn) {
  const auto w = water_60();
  const auto hydrostatic = spsph::TaitHydrostaticDensity::of(w);
  const Real g = 9.81, rho0 = w.reference_density;
  // The references' pow(1 + x, 1/gamma) - 1 keeps x only to about 1e-16 absolute: rho_w0 1e-15.
  const Real tolerance = 1e-15 * rho0;
  for (const Real dz : {1e-3, 1e-2, 0.1, 1.0, 10.0}) {
    const Real below = w.density_at(rho0 * g * dz) - rho0;  // b a depth dz below a, a at p = 0
    EXPECT_NEAR(hydrostatic(-g * dz), below, tolerance + 1e-14 * below) << "dz " << dz;
    const Real above = rho0 * (std::pow(1 - rho0 * g * dz / w.stiffness(), 1 / w.exponent) - 1);
    EXPECT_NEAR(hydrostatic(g * dz), above, tolerance + 1e-14 * std::abs(above)) << "dz " << dz;
    EXPECT_GT(below, 0.0);
    EXPECT_LT(above, 0.0);
  }
  EXPECT_EQ(hydrostatic(0.0), 0.0);
}

template <class B>
class WaterRatesTest : public ::testing::Test {
 protected:
  static constexpr int Dim = B::dim;
  using Memory = typename B::memory_space;
  using Exec = typename B::exec_space;
};
using WaterBackends = spsph::test::BackendsInDims<2, 3>;
TYPED_TEST_SUITE(WaterRatesTest, WaterBackends, spsph::test::BackendName);

/// A jittered block of water with random velocities, densities (+-1 %) and water fractions.
template <int D, class MS>
struct RandomWater {
  spsph::NodeSet<D, MS> nodes;
  spsph::ScalarField<MS> pressure, fraction;
  RandomWater(int n, Real dx, const spsph::TaitWater& w, bool uniform_fraction, std::uint64_t seed, Real jitter = 0.2) {
    spsph::LatticeBlock<D> b;
    for (int d = 0; d < D; ++d) b.count[d] = n;
    b.spacing = dx;
    b.density = w.reference_density;
    nodes = spsph::make_lattice_nodes<D, MS>(b);
    spsph::jitter_positions(nodes.position, jitter * dx, seed);
    pressure = spsph::ScalarField<MS>("p", nodes.size());
    fraction = spsph::ScalarField<MS>("phi_w", nodes.size());
    auto u = Kokkos::create_mirror_view(nodes.velocity);
    auto rho = Kokkos::create_mirror_view(nodes.density);
    auto p = Kokkos::create_mirror_view(pressure);
    auto phi = Kokkos::create_mirror_view(fraction);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<Real> unit(-1, 1);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      for (int d = 0; d < D; ++d) u(i, d) = 0.5 * unit(rng);
      rho(i) = w.reference_density * (1 + 0.01 * unit(rng));
      p(i) = w.pressure(rho(i));
      phi(i) = uniform_fraction ? 1 : 0.7 + 0.3 * unit(rng);
    }
    Kokkos::deep_copy(nodes.velocity, u);
    Kokkos::deep_copy(nodes.density, rho);
    Kokkos::deep_copy(pressure, p);
    Kokkos::deep_copy(fraction, phi);
  }
  spsph::WaterParticles<D, MS> particles() const {
    return {nodes.velocity, nodes.mass, nodes.density, pressure, fraction};
  }
};

/// Brute-force reference of kernels/WaterRates.hpp, written out from Eqs. (8.38), (8.48), (4.71)
/// and the Fourtakas-corrected diffusion term, over every pair within the support.
template <int D, class Host>
void reference_water_rates(const Host& x, const Host& u, const std::vector<Real>& m, const std::vector<Real>& rho,
                           const std::vector<Real>& p, const std::vector<Real>& phi, const Host& xd,
                           const std::vector<Real>& md, const std::vector<Real>& rhod, const spsph::TaitWater& w,
                           const spsph::CubicSplineKernel<D>& kernel, const spsph::WaterMomentumParameters<D>& params,
                           std::size_t a, Real (&acc)[D], Real& drho) {
  const Real h = kernel.h;
  for (int d = 0; d < D; ++d) acc[d] = params.body_force[d];
  drho = 0;
  auto pair = [&](Real xb[D], Real ub[D], Real mb_phi, Real rho_b, Real p_b, bool water) {
    Real xab[D], r2 = 0, uab[D], udx = 0;
    for (int d = 0; d < D; ++d) {
      xab[d] = x(a, d) - xb[d];
      uab[d] = u(a, d) - ub[d];
      r2 += xab[d] * xab[d];
      udx += uab[d] * xab[d];
    }
    const Real r = std::sqrt(r2);
    if (r == 0 || r >= kernel.support_radius()) return;
    spsph::Vec<D> xv;
    for (int d = 0; d < D; ++d) xv[d] = xab[d];
    const auto dw = kernel.gradient(xv, r);
    const Real volume = mb_phi / rho_b;
    Real div = 0, xdw = 0, gx = 0;
    for (int d = 0; d < D; ++d) div += volume * (ub[d] - u(a, d)) * dw[d], xdw += xab[d] * dw[d];
    for (int d = 0; d < D; ++d) gx += params.body_force[d] * xab[d];
    drho -= rho[a] * div;  // -rho_a sum_b V_b (u_b - u_a) . grad_a W
    Real pi = 0;
    if (udx < 0) {
      const Real mu = h * udx / (r2 + 0.01 * h * h);
      pi = (-params.av_alpha * params.sound_speed * mu + params.av_beta * mu * mu) / (0.5 * (rho[a] + rho_b));
    }
    for (int d = 0; d < D; ++d) acc[d] -= mb_phi * (p[a] / (rho[a] * rho[a]) + p_b / (rho_b * rho_b) + pi) * dw[d];
    if (water && params.density_diffusion > 0) {
      const Real rho_h =
          w.reference_density * (std::pow(1 - w.reference_density * gx / w.stiffness(), 1 / w.exponent) - 1);
      drho += params.density_diffusion * h * w.sound_speed * volume * 2 * (rho_b - rho[a] - rho_h) * (-xdw) /
              (r2 + 0.01 * h * h);
    }
  };
  for (std::size_t b = 0; b < x.extent(0); ++b) {
    Real xb[D], ub[D];
    for (int d = 0; d < D; ++d) xb[d] = x(b, d), ub[d] = u(b, d);
    pair(xb, ub, m[b] / phi[b], rho[b], p[b], true);
  }
  for (std::size_t b = 0; b < xd.extent(0); ++b) {
    Real xb[D], ub[D] = {};
    for (int d = 0; d < D; ++d) xb[d] = xd(b, d);
    pair(xb, ub, md[b], rhod[b], w.pressure(rhod[b]), false);
  }
}

template <class V>
std::vector<Real> to_vector(const V& v) {
  const auto h = spsph::test::to_host(v);
  return std::vector<Real>(h.data(), h.data() + h.extent(0));
}

TYPED_TEST(WaterRatesTest, AccelerationAndDensityRateMatchBruteForce) {
  constexpr int D = TestFixture::Dim;
  using MS = typename TestFixture::Memory;
  typename TestFixture::Exec exec;
  const Real dx = 0.02;
  const auto w = water_60();
  const spsph::CubicSplineKernel<D> kernel(1.2 * dx);
  const RandomWater<D, MS> water(D == 2 ? 14 : 6, dx, w, false, 7);
  // "Dummies": a second jittered block below the water, with their own densities.
  const RandomWater<D, MS> dummy(D == 2 ? 14 : 6, dx, w, true, 8);
  {
    auto xd = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), dummy.nodes.position);
    for (std::size_t b = 0; b < xd.extent(0); ++b) xd(b, D - 1) -= (D == 2 ? 14 : 6) * dx;
    Kokkos::deep_copy(dummy.nodes.position, xd);
  }
  const Real radius = 1.1 * kernel.support_radius();  // a Verlet skin: pairs beyond the support add 0
  const auto list = spsph::find_neighbours(exec, water.nodes.position, water.nodes.position, radius);
  spsph::PairKernelCache<D, MS> pairs;
  spsph::update_pair_kernel_cache(exec, list, water.nodes.position, water.nodes.position, kernel, pairs);
  spsph::WaterWallSources<D, MS> walls;
  walls.active = true;
  walls.list = spsph::find_neighbours(exec, water.nodes.position, dummy.nodes.position, radius);
  spsph::update_pair_kernel_cache(exec, walls.list, water.nodes.position, dummy.nodes.position, kernel, walls.pairs);
  walls.mass = dummy.nodes.mass, walls.density = dummy.nodes.density, walls.pressure = dummy.pressure;
  spsph::WaterMomentumParameters<D> params;
  params.av_alpha = 0.5, params.av_beta = 0.2, params.sound_speed = 60, params.smoothing_length = 1.2 * dx;
  params.body_force[0] = 5.0, params.body_force[D - 1] = -8.4;  // a tilted gravity
  params.density_diffusion = 0.1, params.water = w;
  const std::size_t n = water.nodes.size();
  spsph::VectorField<D, MS> acc("acc", n);
  spsph::ScalarField<MS> drho("drho", n);
  spsph::WaterSourceRows<D, MS> sources;
  spsph::compute_water_rates(exec, list, pairs, water.particles(), walls, params, sources, acc, drho);
  const auto x = spsph::test::to_host(water.nodes.position), u = spsph::test::to_host(water.nodes.velocity);
  const auto xd = spsph::test::to_host(dummy.nodes.position);
  const auto m = to_vector(water.nodes.mass), rho = to_vector(water.nodes.density), p = to_vector(water.pressure),
             phi = to_vector(water.fraction), md = to_vector(dummy.nodes.mass), rhod = to_vector(dummy.nodes.density);
  const auto acc_h = spsph::test::to_host(acc);
  const auto drho_h = spsph::test::to_host(drho);
  Real acc_scale = 0, drho_scale = 0;
  for (std::size_t a = 0; a < n; ++a) {
    Real ref[D], ref_drho;
    reference_water_rates<D>(x, u, m, rho, p, phi, xd, md, rhod, w, kernel, params, a, ref, ref_drho);
    for (int d = 0; d < D; ++d) acc_scale = std::max(acc_scale, std::abs(ref[d]));
    drho_scale = std::max(drho_scale, std::abs(ref_drho));
  }
  ASSERT_GT(acc_scale, 1.0);
  ASSERT_GT(drho_scale, 1.0);
  for (std::size_t a = 0; a < n; ++a) {
    Real ref[D], ref_drho;
    reference_water_rates<D>(x, u, m, rho, p, phi, xd, md, rhod, w, kernel, params, a, ref, ref_drho);
    for (int d = 0; d < D; ++d) ASSERT_NEAR(acc_h(a, d), ref[d], 1e-11 * acc_scale) << "node " << a << " dim " << d;
    ASSERT_NEAR(drho_h(a), ref_drho, 1e-11 * drho_scale) << "node " << a;
  }
}

TYPED_TEST(WaterRatesTest, DummyDensityRateMatchesBruteForce) {
  constexpr int D = TestFixture::Dim;
  using MS = typename TestFixture::Memory;
  typename TestFixture::Exec exec;
  const Real dx = 0.02;
  const auto w = water_60();
  const spsph::CubicSplineKernel<D> kernel(1.2 * dx);
  const int n = D == 2 ? 12 : 5;
  const RandomWater<D, MS> water(n, dx, w, false, 3);
  const RandomWater<D, MS> dummy(n, dx, w, true, 4);
  {
    auto xd = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), dummy.nodes.position);
    for (std::size_t b = 0; b < xd.extent(0); ++b) xd(b, 0) += (n - 2) * dx;  // overlapping the water's edge
    Kokkos::deep_copy(dummy.nodes.position, xd);
  }
  const auto list = spsph::find_neighbours(exec, dummy.nodes.position, water.nodes.position, kernel.support_radius());
  spsph::PairKernelCache<D, MS> pairs;
  spsph::update_pair_kernel_cache(exec, list, dummy.nodes.position, water.nodes.position, kernel, pairs);
  spsph::ScalarField<MS> rate("rate", dummy.nodes.size());
  spsph::compute_dummy_density_rate(exec, list, pairs, water.particles(), dummy.nodes.density, rate);
  const auto x = spsph::test::to_host(water.nodes.position), u = spsph::test::to_host(water.nodes.velocity);
  const auto xd = spsph::test::to_host(dummy.nodes.position);
  const auto m = to_vector(water.nodes.mass), rho = to_vector(water.nodes.density), phi = to_vector(water.fraction),
             rhod = to_vector(dummy.nodes.density);
  const auto rate_h = spsph::test::to_host(rate);
  int with_water = 0;
  for (std::size_t b = 0; b < xd.extent(0); ++b) {
    Real ref = 0;  // drho_B/dt = -rho_B sum_a V_a (u_a - 0) . grad_B W_Ba
    for (std::size_t a = 0; a < x.extent(0); ++a) {
      spsph::Vec<D> xba;
      Real r2 = 0;
      for (int d = 0; d < D; ++d) xba[d] = xd(b, d) - x(a, d), r2 += xba[d] * xba[d];
      const Real r = std::sqrt(r2);
      if (r == 0 || r >= kernel.support_radius()) continue;
      const auto dw = kernel.gradient(xba, r);
      Real udw = 0;
      for (int d = 0; d < D; ++d) udw += u(a, d) * dw[d];
      ref -= rhod[b] * m[a] / (phi[a] * rho[a]) * udw;
    }
    if (ref != 0) ++with_water;
    ASSERT_NEAR(rate_h(b), ref, 1e-11 * std::max(1.0, std::abs(ref))) << "dummy " << b;
  }
  EXPECT_GT(with_water, 10);
}

TYPED_TEST(WaterRatesTest, CompressionRaisesTheDensityAndPressureForcesConserveMomentum) {
  constexpr int D = TestFixture::Dim;
  using MS = typename TestFixture::Memory;
  typename TestFixture::Exec exec;
  const Real dx = 0.02, strain_rate = 0.5;
  const auto w = water_60();
  const spsph::CubicSplineKernel<D> kernel(1.2 * dx);
  const int n = D == 2 ? 16 : 10;
  RandomWater<D, MS> water(n, dx, w, true, 11, 0.05);
  // u = -eps x: div u = -D eps, so drho/dt = +D eps rho in the interior (Eq. (8.38) with the
  // Chapter 4 sign; the printed sign would give -D eps rho).
  auto x = spsph::test::to_host(water.nodes.position);
  auto u = Kokkos::create_mirror_view(water.nodes.velocity);
  for (std::size_t i = 0; i < water.nodes.size(); ++i)
    for (int d = 0; d < D; ++d) u(i, d) = -strain_rate * x(i, d);
  Kokkos::deep_copy(water.nodes.velocity, u);
  const auto list = spsph::find_neighbours(exec, water.nodes.position, water.nodes.position, kernel.support_radius());
  spsph::PairKernelCache<D, MS> pairs;
  spsph::update_pair_kernel_cache(exec, list, water.nodes.position, water.nodes.position, kernel, pairs);
  spsph::WaterMomentumParameters<D> params;  // no gravity: only pair forces
  params.av_alpha = 0.5, params.sound_speed = 60, params.smoothing_length = 1.2 * dx;
  spsph::VectorField<D, MS> acc("acc", water.nodes.size());
  spsph::ScalarField<MS> drho("drho", water.nodes.size());
  spsph::WaterSourceRows<D, MS> sources;
  spsph::compute_water_rates(exec, list, pairs, water.particles(), spsph::WaterWallSources<D, MS>{}, params, sources,
                             acc, drho);
  const auto acc_h = spsph::test::to_host(acc);
  const auto drho_h = spsph::test::to_host(drho);
  const auto m = to_vector(water.nodes.mass), rho = to_vector(water.nodes.density);
  const Real lo = 2.5 * dx, hi = (n - 3.5) * dx;  // interior: full kernel support (2.4 dx)
  int interior = 0;
  Real momentum[D] = {}, scale = 0;
  for (std::size_t i = 0; i < water.nodes.size(); ++i) {
    bool inside = true;
    for (int d = 0; d < D; ++d) inside = inside && x(i, d) > lo && x(i, d) < hi;
    if (inside) {
      ++interior;
      EXPECT_NEAR(drho_h(i) / (rho[i] * D * strain_rate), 1.0, 0.05) << "node " << i;
    }
    for (int d = 0; d < D; ++d) momentum[d] += m[i] * acc_h(i, d), scale += std::abs(m[i] * acc_h(i, d));
  }
  EXPECT_GT(interior, 10);
  ASSERT_GT(scale, 0.0);
  for (int d = 0; d < D; ++d) EXPECT_LT(std::abs(momentum[d]), 1e-12 * scale) << "dim " << d;
}

}  // namespace
