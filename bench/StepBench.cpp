// Whole Standard SPH steps (RK4 incl. the neighbour rebuild after the position update) for a 2D
// Drucker-Prager block under gravity on jittered-free lattices of 1e4, 1e5, 1e6 nodes
// (h = 1.2 dx, dt at Courant number 0.2). Counter: node_steps_per_s. For reference, the thesis's
// serial Fortran did about 4.4e4 node-steps/s for Standard SPH (Table 5.4). bytes_per_node: the
// device memory the solver holds (BenchSupport.hpp).

#include <spsph/core/Lattice.hpp>
#include <spsph/core/SmoothingKernel.hpp>
#include <spsph/core/materials/DruckerPrager.hpp>
#include <spsph/kernels/ReorderByCell.hpp>
#include <spsph/kernels/SlicedPairCache.hpp>
#include <spsph/solver/StandardSphSolver.hpp>

#include "BenchSupport.hpp"

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using Exec = spsph::DefaultExecSpace;
using MS = Exec::memory_space;

void standard_sph_steps(benchmark::State& state, bool cache_pair_gradients) {
  constexpr int D = 2;
  spsph::bench::DeviceMemoryMeter meter;
  const int side = static_cast<int>(std::lround(std::sqrt(static_cast<double>(state.range(0)))));
  const double dx = 0.01;
  spsph::LatticeBlock<D> block;
  block.count = {side, side};
  block.spacing = dx;
  block.density = 2000;
  auto nodes = spsph::make_lattice_nodes<D, MS>(block);
  const auto grid = spsph::build_cell_grid(Exec(), nodes.position, 2.4 * dx);
  spsph::reorder_by_cell(Exec(), nodes, grid);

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
  settings.update_positions = true;
  settings.cache_pair_gradients = cache_pair_gradients;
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

void BM_StandardSphStep(benchmark::State& state) { standard_sph_steps(state, true); }
/// The same with x_ij and grad W evaluated in place in each stage (no pair kernel cache).
void BM_StandardSphStepInPlace(benchmark::State& state) { standard_sph_steps(state, false); }

/// The pieces of a step, to see where its time goes: one stage's fused pair loop (velocity gradient
/// + acceleration) and one stage's Drucker-Prager stress rate, on the same block.
template <class PairCache>
void standard_sph_stage_pair_loop(benchmark::State& state) {
  constexpr int D = 2;
  const int side = static_cast<int>(std::lround(std::sqrt(static_cast<double>(state.range(0)))));
  const double dx = 0.01, h = 1.2 * dx;
  spsph::LatticeBlock<D> block;
  block.count = {side, side};
  block.spacing = dx;
  block.density = 2000;
  auto nodes = spsph::make_lattice_nodes<D, MS>(block);
  spsph::jitter_positions(nodes.velocity, 0.01, 3);
  const spsph::CubicSplineKernel<D> w(h);
  const auto list = spsph::find_neighbours(Exec(), nodes.position, nodes.position, w.support_radius());
  spsph::ComponentField<4, MS> stress("stress", nodes.size());
  spsph::TensorField<D, MS> grad("grad", nodes.size()), no_cspm;
  spsph::VectorField<D, MS> acc("acc", nodes.size());
  spsph::MomentumParameters<D> params;
  params.av_alpha = 0.1;
  params.sound_speed = 200;
  params.smoothing_length = h;
  PairCache pairs;
  spsph::update_pair_kernel_cache(Exec(), list, nodes.position, nodes.position, w, pairs);
  spsph::StandardSphSources<D, MS> sources;
  for (auto _ : state) {  // a stage: packing the sources, then the pair loop
    spsph::pack_standard_sph_sources(Exec(), spsph::moving_particles(nodes.velocity, nodes.mass, nodes.density), stress,
                                     false, 0.0, sources);
    spsph::compute_standard_sph_rates(Exec(), list, pairs, sources, stress, params, no_cspm,
                                      spsph::node_rates(grad, acc));
    Exec().fence();
  }
  state.counters["pairs_per_s"] =
      benchmark::Counter(static_cast<double>(list.num_pairs()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["node_stages_per_s"] =
      benchmark::Counter(static_cast<double>(nodes.size()), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_StandardSphStagePairLoop(benchmark::State& state) {
  standard_sph_stage_pair_loop<spsph::PairKernelCache<2, MS>>(state);
}
/// The same loop on the sliced cache (SlicedPairCache.hpp): 8 targets at a time where the build has
/// SIMD lanes (spsph info), else the scalar loop over that layout (the candidate layout for a GPU).
void BM_StandardSphStagePairLoopSliced(benchmark::State& state) {
  standard_sph_stage_pair_loop<spsph::SlicedPairCache<2, MS>>(state);
}

BENCHMARK(BM_StandardSphStagePairLoop)->Apply(spsph::bench::node_counts)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_StandardSphStagePairLoopSliced)
    ->Apply(spsph::bench::node_counts)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_StandardSphStep)->Apply(spsph::bench::node_counts)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_StandardSphStepInPlace)->Apply(spsph::bench::node_counts)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
