// The phase-based core (solver/PhaseSimulation.hpp): the one RK4 loop, its stage times, the
// coupling hook, and that phases of different methods and materials integrate side by side in
// one simulation exactly as each does alone (no coupling: nothing may leak between them).

#include "TestCommon.hpp"

#include <spsph/core/Lattice.hpp>
#include <spsph/core/SmoothingKernel.hpp>
#include <spsph/core/StressPointLayout.hpp>
#include <spsph/core/materials/DruckerPrager.hpp>
#include <spsph/core/materials/LinearElastic.hpp>
#include <spsph/solver/PhaseSimulation.hpp>
#include <spsph/solver/Rk4.hpp>
#include <spsph/solver/StandardSphPhase.hpp>
#include <spsph/solver/StressParticlePhase.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <tuple>
#include <vector>

namespace {

using spsph::Real;
using Exec = spsph::DefaultExecSpace;
using MS = Exec::memory_space;
using Kernel = spsph::CubicSplineKernel<2>;

/// rate = -y (a free function: CUDA lambdas may not live in a test body).
void decay_rate(const spsph::ScalarField<MS>& y, const spsph::ScalarField<MS>& rate) {
  Kokkos::parallel_for(
      "decay_rate", Kokkos::RangePolicy<Exec>(0, y.extent(0)), KOKKOS_LAMBDA(const int i) { rate(i) = -y(i); });
}

TEST(Rk4Field, OneStepOfExponentialDecayIsTheFourthOrderTaylorPolynomial) {
  // dy/dt = -y: classic RK4 gives y1 = y0 (1 - dt + dt^2/2 - dt^3/6 + dt^4/24) exactly.
  spsph::ScalarField<MS> y("y", 3);
  Kokkos::deep_copy(y, 2.0);
  const spsph::rk4::Field<spsph::ScalarField<MS>> field(y, "y");
  const Real dt = 0.1;
  field.begin(Exec());
  for (int s = 0; s < 4; ++s) {
    const spsph::rk4::Stage stage(s, dt);
    decay_rate(field.stage, field.rate);
    field.accumulate(Exec(), stage);
  }
  const auto h = spsph::test::to_host(y);
  const Real expected = 2.0 * (1 - dt + dt * dt / 2 - dt * dt * dt / 6 + dt * dt * dt * dt / 24);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(h(i), expected, 1e-15);
  EXPECT_NEAR(expected, 2.0 * std::exp(-dt), 2.0 * 1e-7);  // fourth order: error ~ dt^5 / 120
}

TEST(Rk4Stage, TimesAndWeightsOfTheClassicScheme) {
  const Real t0 = 2.0, dt = 0.1;
  const Real rate_times[4] = {2.0, 2.05, 2.05, 2.1}, state_times[4] = {2.05, 2.05, 2.1, 2.1};
  Real weights = 0;
  for (int s = 0; s < 4; ++s) {
    const spsph::rk4::Stage stage(s, dt);
    EXPECT_DOUBLE_EQ(stage.rate_time(t0), rate_times[s]);
    EXPECT_DOUBLE_EQ(stage.state_time(t0), state_times[s]);
    weights += stage.weight_dt();
  }
  EXPECT_DOUBLE_EQ(weights, dt);
}

spsph::LatticeBlock<2> block_at(Real x0, int n) {
  spsph::LatticeBlock<2> b;
  b.origin = {x0, 0.0};
  b.count = {n, n};
  b.spacing = 0.1;
  b.density = 2000;
  return b;
}

/// The options both phases share (SphSettings): a block falling under gravity, positions moving.
template <class Settings>
Settings falling_block_settings() {
  Settings s;
  s.dt = 2e-5;
  s.smoothing_length = 0.12;
  s.gravity[1] = -9.81;
  s.av_alpha = 0.1;
  s.update_positions = true;
  return s;
}

spsph::StandardSphSettings<2> standard_settings() { return falling_block_settings<spsph::StandardSphSettings<2>>(); }

spsph::StressParticleSettings<2> stress_particle_settings() {
  auto s = falling_block_settings<spsph::StressParticleSettings<2>>();
  s.point_motion = spsph::StressPointMotion::InterpolatedVelocity;
  return s;
}

spsph::LinearElastic elastic() {
  spsph::LinearElastic e;
  e.young_modulus = 1e6;
  e.poisson_ratio = 0.3;
  return e;
}

spsph::DruckerPrager soil() {
  spsph::DruckerPrager dp;
  dp.elastic = elastic();
  dp.cohesion = 100;
  dp.friction_angle = 0.5;
  return dp;
}

using StandardPhase = spsph::StandardSphPhase<2, spsph::LinearElastic, Kernel, Exec>;
using SoilPhase = spsph::StressParticlePhase<2, spsph::DruckerPrager, Kernel, Exec>;

StandardPhase standard_phase() {
  return StandardPhase(spsph::make_lattice_nodes<2, MS>(block_at(0.0, 8)), elastic(), Kernel(0.12), standard_settings(),
                       spsph::NodeConstraints<2, MS>());
}

SoilPhase soil_phase() {
  const auto block = block_at(5.0, 8);
  return SoilPhase(spsph::make_lattice_nodes<2, MS>(block),
                   spsph::make_inside_stress_points<2, MS>(block, spsph::InsideConfiguration::SP2), soil(),
                   Kernel(0.12), stress_particle_settings(), spsph::NodeConstraints<2, MS>());
}

/// Records every call of the coupling hook: the time and how many phases it saw.
struct RecordingCoupling {
  std::vector<Real>* times;
  std::vector<int>* phase_counts;
  template <class... Phases>
  void add_rates(Real t, Phases&...) {
    times->push_back(t);
    phase_counts->push_back(static_cast<int>(sizeof...(Phases)));
  }
};

TEST(PhaseSimulation, CouplingsSeeEveryPhaseAtEveryStageTime) {
  std::vector<Real> times;
  std::vector<int> counts;
  spsph::PhaseSimulation<2, Exec, std::tuple<StandardPhase, SoilPhase>, std::tuple<RecordingCoupling>> sim(
      2e-5, standard_phase(), soil_phase(), RecordingCoupling{&times, &counts});
  sim.step();
  sim.step();
  const std::vector<Real> expected = {0, 1e-5, 1e-5, 2e-5, 2e-5, 3e-5, 3e-5, 4e-5};
  ASSERT_EQ(times.size(), expected.size());
  for (std::size_t k = 0; k < times.size(); ++k) {
    EXPECT_NEAR(times[k], expected[k], 1e-18) << "call " << k;
    EXPECT_EQ(counts[k], 2);
  }
  EXPECT_EQ(sim.steps(), 2);
  EXPECT_DOUBLE_EQ(sim.time(), 4e-5);
  EXPECT_EQ(sim.phase_count(), 2u);
}

TEST(PhaseSimulation, UncoupledPhasesIntegrateAsEachDoesAlone) {
  // A Standard SPH elastic block and a Stress-Particle Drucker-Prager block, apart, falling under
  // gravity with moving positions: side by side in one simulation, each must be bitwise what it
  // is alone (their own lists, fields and materials; the shared loop adds nothing).
  spsph::PhaseSimulation<2, Exec, std::tuple<StandardPhase, SoilPhase>> both(2e-5, standard_phase(), soil_phase());
  spsph::PhaseSimulation<2, Exec, std::tuple<StandardPhase>> standard_alone(2e-5, standard_phase());
  spsph::PhaseSimulation<2, Exec, std::tuple<SoilPhase>> soil_alone(2e-5, soil_phase());
  for (int s = 0; s < 30; ++s) {
    both.step();
    standard_alone.step();
    soil_alone.step();
  }
  auto expect_same = [](const auto& a, const auto& b, const char* what) {
    const auto ha = spsph::test::to_host(a), hb = spsph::test::to_host(b);
    ASSERT_EQ(ha.extent(0), hb.extent(0));
    std::size_t differ = 0;
    for (std::size_t i = 0; i < ha.extent(0); ++i)
      for (std::size_t c = 0; c < ha.extent(1); ++c) differ += ha(i, c) != hb(i, c);
    EXPECT_EQ(differ, 0u) << what;
  };
  expect_same(both.phase<0>().nodes().position, standard_alone.phase<0>().nodes().position, "standard positions");
  expect_same(both.phase<0>().stress(), standard_alone.phase<0>().stress(), "standard stress");
  expect_same(both.phase<1>().nodes().velocity, soil_alone.phase<0>().nodes().velocity, "soil node velocity");
  expect_same(both.phase<1>().stress_points().stress, soil_alone.phase<0>().stress_points().stress, "soil stress");
  expect_same(both.phase<1>().stress_points().position, soil_alone.phase<0>().stress_points().position,
              "stress-point positions");
  // And they did move: the blocks fell (u_y < 0) under gravity.
  const auto u = spsph::test::to_host(both.phase<1>().nodes().velocity);
  EXPECT_LT(u(0, 1), 0.0);
}

}  // namespace
