// Throughput of the neighbour machinery on jittered 2D lattices of 1e4, 1e5 and 1e6 particles
// (h = 1.2 dx, support 2h, about 18 neighbours each):
//   BM_CellGridBuild      binning only (bounding box, counting sort, per-cell sort)
//   BM_NeighbourListBuild binning + CSR list refill: the whole neighbour search of one step
//   BM_DensityAndGradient a representative pair loop: density summation + velocity gradient
// Counters: particles_per_s and pairs_per_s (rates over the benchmark's wall time).

#include "reference/UnfusedVelocityGradient.hpp"

#include <spsph/core/Lattice.hpp>
#include <spsph/core/SmoothingKernel.hpp>
#include <spsph/kernels/DensitySummation.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/ReorderByCell.hpp>
#include <spsph/kernels/VelocityGradient.hpp>

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using Exec = spsph::DefaultExecSpace;
using MS = Exec::memory_space;
constexpr int D = 2;
constexpr spsph::Real dx = 0.01;
constexpr spsph::Real h_over_dx = 1.2;

spsph::NodeSet<D, MS> jittered_lattice(std::int64_t target_count) {
  const int side = static_cast<int>(std::lround(std::sqrt(static_cast<double>(target_count))));
  spsph::LatticeBlock<D> block;
  block.count = {side, side};
  block.spacing = dx;
  block.density = 2000;
  auto nodes = spsph::make_lattice_nodes<D, MS>(block);
  spsph::jitter_positions(nodes.position, 0.2 * dx, 1234);
  spsph::jitter_positions(nodes.velocity, 0.1, 99);
  // Cell order, as a solver would keep it, so the benchmark measures the kernels, not cache misses
  // of the generator's numbering.
  const auto grid = spsph::build_cell_grid(Exec(), nodes.position, 2 * h_over_dx * dx);
  spsph::reorder_by_cell(Exec(), nodes, grid);
  return nodes;
}

void set_counters(benchmark::State& state, std::size_t particles, std::size_t pairs) {
  state.counters["particles"] = static_cast<double>(particles);
  state.counters["pairs"] = static_cast<double>(pairs);
  state.counters["particles_per_s"] =
      benchmark::Counter(static_cast<double>(particles), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["pairs_per_s"] =
      benchmark::Counter(static_cast<double>(pairs), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_CellGridBuild(benchmark::State& state) {
  const auto nodes = jittered_lattice(state.range(0));
  const spsph::CubicSplineKernel<D> w(h_over_dx * dx);
  for (auto _ : state) {
    auto grid = spsph::build_cell_grid(Exec(), nodes.position, w.support_radius());
    benchmark::DoNotOptimize(grid.sorted.data());
  }
  set_counters(state, nodes.size(), 0);
}

void BM_NeighbourListBuild(benchmark::State& state) {
  const auto nodes = jittered_lattice(state.range(0));
  const spsph::CubicSplineKernel<D> w(h_over_dx * dx);
  // As in a solver step: rebin, then refill the list kept from the previous step.
  spsph::NeighbourList<MS> list;
  for (auto _ : state) {
    const auto grid = spsph::build_cell_grid(Exec(), nodes.position, w.support_radius());
    spsph::update_neighbour_list(Exec(), list, nodes.position, grid, w.support_radius());
    benchmark::DoNotOptimize(list.neighbours.data());
  }
  set_counters(state, nodes.size(), list.num_pairs());
}

void BM_DensityAndGradient(benchmark::State& state) {
  const auto nodes = jittered_lattice(state.range(0));
  const spsph::CubicSplineKernel<D> w(h_over_dx * dx);
  const auto list = spsph::find_neighbours(Exec(), nodes.position, nodes.position, w.support_radius());
  spsph::ScalarField<MS> rho("rho", nodes.size());
  spsph::TensorField<D, MS> grad("grad", nodes.size());
  for (auto _ : state) {
    spsph::compute_density_summation(Exec(), list, nodes.position, nodes.position, nodes.mass, w, rho);
    spsph::compute_velocity_gradient(Exec(), list, nodes.position, nodes.velocity, nodes.position, nodes.velocity,
                                     nodes.mass, nodes.density, w, grad);
    Exec().fence();
  }
  set_counters(state, nodes.size(), list.num_pairs());
}

#define SPSPH_SIZES ->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime()
BENCHMARK(BM_CellGridBuild) SPSPH_SIZES;
BENCHMARK(BM_NeighbourListBuild) SPSPH_SIZES;
BENCHMARK(BM_DensityAndGradient) SPSPH_SIZES;

}  // namespace
