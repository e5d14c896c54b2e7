// Whole two-phase steps (thesis Chapter 8): a saturated soil block (Drucker-Prager, phi_s = 0.6)
// with water nodes overlapping it, the soil by Standard SPH or by Stress-Particle SPH (outside IIB,
// moving), the water by WCSPH, coupled by pore pressure and the linear drag, on lattices of
// 1e4, 1e5, 1e6 particles in all (half soil nodes, half water nodes; h = 1.2 dx, dt at Courant
// 0.2 of the soil's sound speed). No walls: the step's own cost. Counters: particles_per_s (soil
// nodes + water nodes advanced per second; stress-points not counted) and bytes_per_node (device
// memory per particle, BenchSupport.hpp).
//   ./build/openmp/bench/spsph-bench --benchmark_filter=TwoPhase

#include <spsph/core/Lattice.hpp>
#include <spsph/core/SmoothingKernel.hpp>
#include <spsph/core/StressPointLayout.hpp>
#include <spsph/core/materials/DruckerPrager.hpp>
#include <spsph/kernels/ReorderByCell.hpp>
#include <spsph/solver/PhaseSimulation.hpp>
#include <spsph/solver/SoilWaterCoupling.hpp>
#include <spsph/solver/StandardSphPhase.hpp>
#include <spsph/solver/StressParticlePhase.hpp>
#include <spsph/solver/WaterPhase.hpp>

#include "BenchSupport.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <tuple>

namespace {

using Exec = spsph::DefaultExecSpace;
using MS = Exec::memory_space;
constexpr int D = 2;
constexpr double kDx = 0.01, kPhi = 0.6, kGrain = 2600, kWater = 1000;
using Kernel = spsph::CubicSplineKernel<D>;

spsph::NodeSet<D, MS> block_nodes(std::int64_t count, double density) {
  const int side = static_cast<int>(std::lround(std::sqrt(static_cast<double>(count))));
  spsph::LatticeBlock<D> block;
  block.count = {side, side};
  block.spacing = kDx;
  block.density = density;
  block.placement = spsph::LatticePlacement::CellCentred;
  auto nodes = spsph::make_lattice_nodes<D, MS>(block);
  const auto grid = spsph::build_cell_grid(Exec(), nodes.position, 2.4 * kDx);
  spsph::reorder_by_cell(Exec(), nodes, grid);
  return nodes;
}

spsph::DruckerPrager grit() {
  spsph::DruckerPrager soil;  // Table 8.2's grit
  soil.elastic.young_modulus = 6.916e5;
  soil.elastic.poisson_ratio = 0.3;
  soil.friction_angle = 39 * M_PI / 180;
  return soil;
}

template <class Settings>
void common_settings(Settings& s, double dt) {
  s.smoothing_length = 1.2 * kDx;
  s.dt = dt;
  s.gravity[1] = -9.81;
  s.av_alpha = 0.1;
  s.av_beta = 0.1;
  s.update_positions = true;
}

template <class Soil>
void run_two_phase_steps(benchmark::State& state, spsph::bench::DeviceMemoryMeter& meter, Soil soil,
                         const spsph::NodeSet<D, MS>& soil_nodes, double dt) {
  auto water_nodes = block_nodes(state.range(0) / 2, kWater);
  {  // m = phi_w rho_w V0 where soil is (the whole block here)
    const auto m = water_nodes.mass;
    Kokkos::parallel_for(
        "bench::water_mass", Kokkos::RangePolicy<Exec>(0, water_nodes.size()),
        KOKKOS_LAMBDA(const int a) { m(a) *= 1 - kPhi; });
  }
  spsph::WaterSettings<D> ws;
  common_settings(ws, dt);
  ws.water.reference_density = kWater;
  ws.water.sound_speed = 70;
  const Kernel kernel(1.2 * kDx);
  spsph::SoilWaterSettings cs;
  cs.grain_density = kGrain;
  cs.drag.law = spsph::DragLaw::Linear;
  cs.drag.grain_density = kGrain, cs.drag.water_density = kWater;
  cs.drag.terminal_velocity = 0.05, cs.drag.particle_reynolds = 10;
  using Water = spsph::WaterPhase<D, Kernel, Exec>;
  using Coupling = spsph::SoilWaterCoupling<D, Kernel, Exec>;
  spsph::PhaseSimulation<D, Exec, std::tuple<Soil, Water>, std::tuple<Coupling>> simulation(
      dt, std::move(soil), Water(water_nodes, kernel, ws), Coupling(kernel, cs));
  simulation.step();  // warm-up
  meter.stop();
  for (auto _ : state) simulation.step();
  const double particles = static_cast<double>(soil_nodes.size() + water_nodes.size());
  spsph::bench::report_memory(state, meter, particles);
  state.counters["particles"] = particles;
  state.counters["particles_per_s"] = benchmark::Counter(particles, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_TwoPhaseStepStandardSph(benchmark::State& state) {
  spsph::bench::DeviceMemoryMeter meter;
  const auto soil_nodes = block_nodes(state.range(0) / 2, kPhi * kGrain);
  const auto material = grit();
  spsph::StandardSphSettings<D> settings;
  common_settings(settings, 0.2 * 1.2 * kDx / material.elastic.sound_speed(kPhi * kGrain));
  using Soil = spsph::StandardSphPhase<D, spsph::DruckerPrager, Kernel, Exec>;
  run_two_phase_steps(state, meter,
                      Soil(soil_nodes, material, Kernel(1.2 * kDx), settings, spsph::NodeConstraints<D, MS>()),
                      soil_nodes, settings.dt);
}

void BM_TwoPhaseStepStressParticleIIB(benchmark::State& state) {
  spsph::bench::DeviceMemoryMeter meter;
  const auto soil_nodes = block_nodes(state.range(0) / 2, kPhi * kGrain);
  const auto points = spsph::make_outside_stress_points<D, MS>(soil_nodes, kDx, spsph::OutsideConfiguration::IIB);
  const auto material = grit();
  spsph::StressParticleSettings<D> settings;
  common_settings(settings, 0.2 * 1.2 * kDx / material.elastic.sound_speed(kPhi * kGrain));
  settings.point_motion = spsph::StressPointMotion::FollowNode;
  settings.adaptation.isolated = true;
  using Soil = spsph::StressParticlePhase<D, spsph::DruckerPrager, Kernel, Exec>;
  run_two_phase_steps(state, meter,
                      Soil(soil_nodes, points, material, Kernel(1.2 * kDx), settings, spsph::NodeConstraints<D, MS>()),
                      soil_nodes, settings.dt);
}

}  // namespace

BENCHMARK(BM_TwoPhaseStepStandardSph)->Apply(spsph::bench::node_counts)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TwoPhaseStepStressParticleIIB)
    ->Apply(spsph::bench::node_counts)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
