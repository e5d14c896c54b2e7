// Whole Stress-Particle SPH steps (4 RK4 stages: node <-> stress-point Shepard transfer, node
// constraints, stress return, stress divergence on the nodes with AV, velocity gradient and
// Drucker-Prager stress rate on the stress-points, stage updates) next to Standard SPH steps on the
// same blocks, with positions held fixed (BM_StressParticleStep) and moving
// (BM_StressParticleStepMoving, against BM_StandardSphStep of StepBench.cpp). Same set-up as
// BM_StandardSphStep: 2D Drucker-Prager block under gravity on a lattice of 1e4, 1e5, 1e6 nodes
// (nearest square), dx = 0.01, rho_0 = 2000, reordered by cell, h = 1.2 dx, dt at Courant number
// 0.2, AV alpha = 0.1.
//
// Configurations (Section 4.8.4): inside SP1, SP2, SP3 (1, 2, 3 stress-points per virtual quad)
// and outside IIB (2 per node at (+r, +r), (-r, -r), r = dx/3) and IIIA (3 per node), all with the
// Shepard transfer. Moving: nodes by Eq. (4.113), inside stress-points with their interpolated
// velocity, outside ones following their node with the isolated-node adaptation (C), as the case
// driver sets them up; every step then refreshes weights, gradients and the AV pair cache.
// Counters: nodes, stress_points, pairs (node->stress-point + stress-point->node + node->node list
// entries the solver holds), node_steps_per_s, bytes_per_node (device memory, BenchSupport.hpp). The cost ratio to
// Standard SPH is time(BM_StressParticleStep) / time(BM_StandardSphStepFixedPositions) at the same node count; the
// thesis's serial code paid 2.0x (SP1), 3.45x (SP2) and 5.4x (SP3) (Table 5.4).

#include <spsph/core/Lattice.hpp>
#include <spsph/core/SmoothingKernel.hpp>
#include <spsph/core/StressPointLayout.hpp>
#include <spsph/core/materials/DruckerPrager.hpp>
#include <spsph/kernels/ReorderByCell.hpp>
#include <spsph/solver/StandardSphSolver.hpp>
#include <spsph/solver/StressParticleSolver.hpp>

#include "BenchSupport.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <string>

namespace {

using Exec = spsph::DefaultExecSpace;
using MS = Exec::memory_space;
constexpr int D = 2;
constexpr double kDx = 0.01;
constexpr double kDensity = 2000;

/// Stress-point configurations benchmarked; the value is the benchmark's first argument.
enum Configuration : std::int64_t { kSP1 = 0, kSP2 = 1, kSP3 = 2, kIIB = 3, kIIIA = 4 };

bool is_outside(std::int64_t config) { return config == kIIB || config == kIIIA; }

const char* configuration_label(std::int64_t config) {
  switch (config) {
    case kSP1:
      return "SP1";
    case kSP2:
      return "SP2";
    case kSP3:
      return "SP3";
    case kIIB:
      return "IIB";
    case kIIIA:
      return "IIIA";
  }
  return "?";
}

spsph::LatticeBlock<D> make_block(std::int64_t node_count) {
  const int side = static_cast<int>(std::lround(std::sqrt(static_cast<double>(node_count))));
  spsph::LatticeBlock<D> block;
  block.count = {side, side};
  block.spacing = kDx;
  block.density = kDensity;
  return block;
}

/// Lattice nodes of `block`, reordered by cell as a solver keeps them.
spsph::NodeSet<D, MS> make_nodes(const spsph::LatticeBlock<D>& block) {
  auto nodes = spsph::make_lattice_nodes<D, MS>(block);
  const auto grid = spsph::build_cell_grid(Exec(), nodes.position, 2.4 * kDx);
  spsph::reorder_by_cell(Exec(), nodes, grid);
  return nodes;
}

spsph::DruckerPrager make_soil() {
  spsph::DruckerPrager soil;
  soil.elastic.young_modulus = 8e7;
  soil.elastic.poisson_ratio = 0.3;
  soil.cohesion = 1e3;
  soil.friction_angle = 30 * M_PI / 180;
  return soil;
}

/// Stress-points of `config` for `block` (whose nodes, reordered, are `nodes`). Inside
/// stress-points come out quad by quad and are reordered by cell here like the nodes; outside ones
/// are numbered after their owners, which already are in cell order.
spsph::StressPointSet<D, MS> make_stress_points(std::int64_t config, const spsph::LatticeBlock<D>& block,
                                                const spsph::NodeSet<D, MS>& nodes) {
  if (is_outside(config))
    return spsph::make_outside_stress_points<D, MS>(
        nodes, kDx, config == kIIB ? spsph::OutsideConfiguration::IIB : spsph::OutsideConfiguration::IIIA);
  const auto inside = config == kSP1   ? spsph::InsideConfiguration::SP1
                      : config == kSP2 ? spsph::InsideConfiguration::SP2
                                       : spsph::InsideConfiguration::SP3;
  auto points = spsph::make_inside_stress_points<D, MS>(block, inside);
  const auto grid = spsph::build_cell_grid(Exec(), points.position, 2.4 * kDx);
  // Velocity, stress and plastic strain are zero and owner is -1 everywhere: only these differ.
  points.position = spsph::gather_rows(Exec(), points.position, grid.sorted);
  points.mass = spsph::gather_rows(Exec(), points.mass, grid.sorted);
  points.density = spsph::gather_rows(Exec(), points.density, grid.sorted);
  Exec().fence();
  return points;
}

/// List entries of the three neighbour lists a Stress-Particle phase builds (it does not expose the
/// node -> node one), within the kernel support, counted on a separate build before the solver
/// exists.
double stress_particle_pairs(const spsph::NodeSet<D, MS>& nodes, const spsph::StressPointSet<D, MS>& points,
                             double radius) {
  const auto node_to_points = spsph::find_neighbours(Exec(), nodes.position, points.position, radius);
  const auto node_to_nodes = spsph::find_neighbours(Exec(), nodes.position, nodes.position, radius);
  // The point -> node list holds the same pairs as node -> point, seen from the other side.
  return 2.0 * static_cast<double>(node_to_points.num_pairs()) + static_cast<double>(node_to_nodes.num_pairs());
}

/// One Stress-Particle step per iteration on the block, positions fixed or moving.
void run_stress_particle_steps(benchmark::State& state, bool moving) {
  spsph::bench::DeviceMemoryMeter meter;
  const std::int64_t config = state.range(0);
  const auto block = make_block(state.range(1));
  auto nodes = make_nodes(block);
  auto points = make_stress_points(config, block, nodes);

  const auto soil = make_soil();
  spsph::StressParticleSettings<D> settings;
  settings.smoothing_length = 1.2 * kDx;
  settings.dt = 0.2 * settings.smoothing_length / soil.sound_speed(kDensity);
  settings.gravity[1] = -9.81;
  settings.av_alpha = 0.1;
  // transfer: the default, Shepard (SPH-CSPM) interpolation between nodes and stress-points.
  if (moving) {
    settings.update_positions = true;
    settings.point_motion =
        is_outside(config) ? spsph::StressPointMotion::FollowNode : spsph::StressPointMotion::InterpolatedVelocity;
    settings.adaptation.isolated = is_outside(config);
  }
  const spsph::CubicSplineKernel<D> kernel(settings.smoothing_length);
  const double pairs = stress_particle_pairs(nodes, points, kernel.support_radius());
  spsph::StressParticleSolver<D, spsph::DruckerPrager, spsph::CubicSplineKernel<D>, Exec> solver(
      nodes, points, soil, kernel, settings, spsph::NodeConstraints<D, MS>());
  solver.step();  // warm-up: first-touch of all work arrays
  meter.stop();
  for (auto _ : state) solver.step();
  spsph::bench::report_memory(state, meter, static_cast<double>(nodes.size()));
  state.SetLabel(configuration_label(config));
  state.counters["nodes"] = static_cast<double>(nodes.size());
  state.counters["stress_points"] = static_cast<double>(points.size());
  state.counters["pairs"] = pairs;
  state.counters["node_steps_per_s"] =
      benchmark::Counter(static_cast<double>(nodes.size()), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_StressParticleStep(benchmark::State& state) { run_stress_particle_steps(state, false); }
void BM_StressParticleStepMoving(benchmark::State& state) { run_stress_particle_steps(state, true); }

/// BM_StandardSphStep with positions held fixed (no position update, no neighbour rebuild): the
/// reference for the Stress-Particle cost ratio.
void BM_StandardSphStepFixedPositions(benchmark::State& state) {
  spsph::bench::DeviceMemoryMeter meter;
  const auto block = make_block(state.range(0));
  auto nodes = make_nodes(block);
  const auto soil = make_soil();
  spsph::StandardSphSettings<D> settings;
  settings.smoothing_length = 1.2 * kDx;
  settings.dt = 0.2 * settings.smoothing_length / soil.sound_speed(kDensity);
  settings.gravity[1] = -9.81;
  settings.av_alpha = 0.1;
  settings.update_positions = false;
  spsph::StandardSphSolver<D, spsph::DruckerPrager, spsph::CubicSplineKernel<D>, Exec> solver(
      nodes, soil, spsph::CubicSplineKernel<D>(settings.smoothing_length), settings, spsph::NodeConstraints<D, MS>());
  solver.step();  // warm-up: first-touch of all work arrays
  meter.stop();
  for (auto _ : state) solver.step();
  spsph::bench::report_memory(state, meter, static_cast<double>(nodes.size()));
  state.counters["nodes"] = static_cast<double>(nodes.size());
  state.counters["node_steps_per_s"] =
      benchmark::Counter(static_cast<double>(nodes.size()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["pairs"] = static_cast<double>(solver.neighbours().num_pairs());
}

void stress_particle_args(benchmark::internal::Benchmark* b) {
  for (std::int64_t config : {kSP1, kSP2, kSP3, kIIB, kIIIA})
    for (std::int64_t n : {10000, 100000, 1000000, 10000000})
      if (n < 10000000 || spsph::bench::large_sizes()) b->Args({config, n});
}

BENCHMARK(BM_StandardSphStepFixedPositions)
    ->Apply(spsph::bench::node_counts)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_StressParticleStep)
    ->ArgNames({"config", "nodes"})
    ->Apply(stress_particle_args)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_StressParticleStepMoving)
    ->ArgNames({"config", "nodes"})
    ->Apply(stress_particle_args)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
