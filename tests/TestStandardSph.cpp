// Standard SPH solver: conservation, a uniform state staying uniform, and the 1D elastic bar of
// Section 5.2 against the analytic d'Alembert solution (with AV it follows the square wave; without
// AV Standard SPH shows the tensile instability); a 2D block steps bitwise alike with the pair
// gradients cached or evaluated in place.

#include "BarAnalytic.hpp"
#include "TestCommon.hpp"

#include <spsph/core/Lattice.hpp>
#include <spsph/core/SmoothingKernel.hpp>
#include <spsph/core/materials/DruckerPrager.hpp>
#include <spsph/core/materials/LinearElastic.hpp>
#include <spsph/solver/StandardSphSolver.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

using spsph::Real;
using Exec = spsph::DefaultExecSpace;
using MS = Exec::memory_space;

struct BarRun {
  std::vector<double> time, stress_at_probe, velocity_at_x0;
  double momentum_initial = 0, momentum_final = 0;
};

/// 81-node steel bar of Dyka et al. (1997): dx = 1.66625 mm, h = dx, dt = 0.25 us.
BarRun run_bar(double av_alpha, double av_beta, double end_time) {
  const int n = 81;
  const double dx = spsph::test::dyka_bar_length / (n - 1);
  const auto nodes = spsph::test::dyka_bar_nodes<MS>(n);
  spsph::LinearElastic steel;
  steel.young_modulus = 200e9;
  spsph::StandardSphSettings<1> settings;
  settings.dt = 2.5e-7;
  settings.smoothing_length = dx;
  settings.av_alpha = av_alpha;
  settings.av_beta = av_beta;
  settings.update_positions = false;
  spsph::StandardSphSolver<1, spsph::LinearElastic, spsph::CubicSplineKernel<1>, Exec> solver(
      nodes, steel, spsph::CubicSplineKernel<1>(dx), settings, spsph::NodeConstraints<1, MS>());
  BarRun run;
  auto momentum = [&]() {
    auto u = spsph::test::to_host(solver.nodes().velocity);
    auto m = spsph::test::to_host(solver.nodes().mass);
    double p = 0;
    for (int i = 0; i < n; ++i) p += m(i) * u(i, 0);
    return p;
  };
  run.momentum_initial = momentum();
  const long steps = std::lround(end_time / settings.dt);
  for (long s = 0; s < steps; ++s) {
    solver.step();
    auto stress = spsph::test::to_host(solver.stress());
    auto u = spsph::test::to_host(solver.nodes().velocity);
    run.time.push_back(solver.time());
    run.stress_at_probe.push_back(stress(21, spsph::StressLayout<1>::xx));
    run.velocity_at_x0.push_back(u(0, 0));
  }
  run.momentum_final = momentum();
  return run;
}

TEST(StandardSphBar, ConservesMomentumExactly) {
  const auto run = run_bar(0.5, 1.0, 20e-6);
  EXPECT_NEAR(run.momentum_final, run.momentum_initial, 1e-12 * std::abs(run.momentum_initial));
}

TEST(StandardSphBar, WithArtificialViscosityFollowsTheAnalyticSquareWave) {
  const auto run = run_bar(0.5, 1.0, 100e-6);
  const double length = 0.1333, rho = 7833, c = std::sqrt(200e9 / rho);
  const spsph::test::BarAnalytic exact{length, -5.0, rho, c};
  const double x = 21 * length / 80;           // node 21, x = 0.035 m
  const double plateau = 0.5 * rho * c * 5.0;  // 98.95 MPa
  EXPECT_NEAR(plateau, 98.95e6, 0.01e6);
  // Plateau values: mean SPH stress over the middle of each analytic plateau within 10%.
  int plateaus = 0;
  for (double t_mid : {7e-6, 45.8e-6, 59.7e-6, 98.6e-6}) {
    const double expected = exact.stress(x, t_mid);
    double sum = 0;
    int count = 0;
    for (std::size_t k = 0; k < run.time.size(); ++k)
      if (std::abs(run.time[k] - t_mid) < 3e-6) sum += run.stress_at_probe[k], ++count;
    ASSERT_GT(count, 0);
    EXPECT_NEAR(sum / count, expected, 0.1 * plateau) << "t = " << t_mid;
    ++plateaus;
  }
  EXPECT_EQ(plateaus, 4);
  // Switch times: where the SPH stress crosses half the plateau, within 3 us of the analytic ones.
  for (double t_switch : {13.522e-6, 39.239e-6, 52.430e-6, 66.283e-6, 92.0e-6}) {
    const double before = exact.stress(x, t_switch - 2e-6), after = exact.stress(x, t_switch + 2e-6);
    const double level = 0.5 * (before + after);
    double crossing = -1;
    for (std::size_t k = 1; k < run.time.size(); ++k) {
      if (std::abs(run.time[k] - t_switch) > 5e-6) continue;
      const double a = run.stress_at_probe[k - 1] - level, b = run.stress_at_probe[k] - level;
      if ((a <= 0 && b > 0) || (a >= 0 && b < 0)) {
        crossing = run.time[k];
        break;
      }
    }
    ASSERT_GT(crossing, 0) << "no switch near t = " << t_switch;
    EXPECT_NEAR(crossing, t_switch, 3e-6);
  }
}

/// Largest |u(0, t) - u_exact(0, t)| away from (+/- 4 us of) the analytic velocity switches, i.e. on
/// the plateaus of the square wave, where smearing alone gives no error.
double max_plateau_velocity_error(const BarRun& run) {
  const double length = 0.1333, rho = 7833, c = std::sqrt(200e9 / rho);
  const spsph::test::BarAnalytic exact{length, -5.0, rho, c};
  const double switches[] = {6.596e-6, 46.166e-6, 59.356e-6, 98.927e-6};
  double error = 0;
  int non_finite = 0;  // std::max drops a NaN: count them instead
  for (std::size_t k = 0; k < run.time.size(); ++k) {
    non_finite += std::isfinite(run.velocity_at_x0[k]) ? 0 : 1;
    bool near_switch = false;
    for (double s : switches) near_switch = near_switch || std::abs(run.time[k] - s) < 4e-6;
    if (!near_switch) error = std::max(error, std::abs(run.velocity_at_x0[k] - exact.velocity(0.0, run.time[k])));
  }
  EXPECT_EQ(non_finite, 0) << "of " << run.time.size() << " velocity samples";
  return error;
}

TEST(StandardSphBar, WithoutArtificialViscosityShowsTheTensileInstability) {
  // With AV the free-end velocity stays within 1 m/s of the -5 / 0 m/s square wave on its plateaus
  // (measured 0.62 m/s); without AV Standard SPH departs by several m/s (measured 2.2 m/s): the
  // instability, not just smearing. It stays below the wave's 5 m/s amplitude: an unbounded or
  // garbage velocity is not the instability the test is after.
  const double with_av = max_plateau_velocity_error(run_bar(0.5, 1.0, 100e-6));
  const double without_av = max_plateau_velocity_error(run_bar(0.0, 0.0, 100e-6));
  EXPECT_LT(with_av, 1.0);
  EXPECT_GT(without_av, 1.5);
  EXPECT_LT(without_av, 5.0);
}

}  // namespace

namespace {

/// A 2D Drucker-Prager block under gravity with moving positions (the bench's step), `steps`
/// steps with the pair gradients cached or evaluated in place; returns positions, velocities and
/// stresses, flattened.
std::vector<double> run_block(bool cache_pair_gradients, int steps) {
  constexpr int D = 2;
  const double dx = 0.01;
  spsph::LatticeBlock<D> block;
  block.count = {12, 10};
  block.spacing = dx;
  block.density = 2000;
  auto nodes = spsph::make_lattice_nodes<D, MS>(block);
  spsph::jitter_positions(nodes.position, 0.1 * dx, 7);
  spsph::jitter_positions(nodes.velocity, 0.05, 8);  // a random velocity field, so that the AV acts
  spsph::DruckerPrager soil;
  soil.elastic.young_modulus = 8e7;
  soil.elastic.poisson_ratio = 0.3;
  soil.cohesion = 1e3;
  soil.friction_angle = 30 * M_PI / 180;
  spsph::StandardSphSettings<D> settings;
  settings.smoothing_length = 1.2 * dx;
  settings.dt = 0.2 * settings.smoothing_length / soil.sound_speed(2000.0);
  settings.gravity[1] = -9.81;
  settings.av_alpha = 0.1;
  settings.av_beta = 0.1;
  settings.update_positions = true;
  settings.cache_pair_gradients = cache_pair_gradients;
  spsph::StandardSphSolver<D, spsph::DruckerPrager, spsph::CubicSplineKernel<D>, Exec> solver(
      nodes, soil, spsph::CubicSplineKernel<D>(settings.smoothing_length), settings, spsph::NodeConstraints<D, MS>());
  for (int s = 0; s < steps; ++s) solver.step();
  std::vector<double> state;
  const auto x = spsph::test::to_host(solver.nodes().position);
  const auto u = spsph::test::to_host(solver.nodes().velocity);
  const auto sigma = spsph::test::to_host(solver.stress());
  for (std::size_t i = 0; i < x.extent(0); ++i) {
    for (int d = 0; d < D; ++d) state.push_back(x(i, d)), state.push_back(u(i, d));
    for (std::size_t c = 0; c < sigma.extent(1); ++c) state.push_back(sigma(i, c));
  }
  return state;
}

}  // namespace

TEST(StandardSphBlock, PairGradientsInPlaceAreBitwiseTheCachedOnes) {
  const auto cached = run_block(true, 30), in_place = run_block(false, 30);
  ASSERT_EQ(cached.size(), in_place.size());
  std::size_t differ = 0;
  double moved = 0;
  for (std::size_t k = 0; k < cached.size(); ++k) {
    differ += cached[k] != in_place[k];
    moved = std::max(moved, std::abs(cached[k]));
  }
  EXPECT_EQ(differ, 0u);
  EXPECT_TRUE(std::isfinite(moved) && moved > 0);
}
