#pragma once
// The node loop of a Stress-Particle SPH stage (stress_particle_node_stage, StressParticleStage.hpp)
// for 8 (AVX-512) or 4 (AVX2) consecutive nodes at a time, where the artificial viscosity is on.
// Per pass: each node's sums over its stress-point pairs, lane by lane with the scalar loop's own
// code (StressParticleNodeTerms::stress_sums); then the viscosity over the node -> node pairs of a
// SlicedPairCache (SlicedPairCache.hpp), one node per SIMD lane (core/LaneSimd.hpp); then each
// node's boundary terms, body force and store, again the scalar loop's code.
//
// The viscosity was most of this loop's time: two divisions per pair in one dependency chain per
// node (bench/README, "The Stress-Particle node loop's viscosity in lanes"). Each lane does
// accumulate_node_viscosity's operations in the same order on the same pairs (the sliced cache
// keeps the pairs with grad W != 0 in list order; the scalar loop skips the others), selecting its
// old sums where its node has no pair left, so the results are bitwise the scalar loop's
// (TestStressParticleStage compares them). Host builds with AVX-512 or AVX2 only (SPSPH_LANE_SIMD).

#include <spsph/core/LaneSimd.hpp>

#if SPSPH_LANE_SIMD
#include <spsph/kernels/MomentumRate.hpp>
#include <spsph/kernels/ParticleViews.hpp>
#include <spsph/kernels/SlicedPairCache.hpp>
#include <spsph/kernels/SlicedPairLanes.hpp>
#include <spsph/kernels/ViscosityLanes.hpp>

namespace spsph::detail {

/// `terms`: StressParticleNodeTerms (StressParticleStage.hpp); `cache`: the node -> node list's
/// pairs, filled this step; `params`: the stage's AV constants.
template <int Dim, class ExecSpace, class MemorySpace, class Terms>
void stress_particle_node_stage_lanes(const ExecSpace& exec, const SlicedPairCache<Dim, MemorySpace>& cache,
                                      const MovingParticles<Dim, MemorySpace>& nodes,
                                      const MomentumParameters<Dim>& params, const Terms& terms) {
  using V = simd::Reals;
  using M = simd::Masks;
  using Lanes = SlicedPairLanes<Dim, MemorySpace>;
  constexpr int W = Lanes::W;
  const Lanes lanes(cache);
  const auto velocity = nodes.velocity;
  const auto mass = nodes.mass;
  const auto density = nodes.density;
  const ViscosityLanes viscosity(params);
  Kokkos::parallel_for(
      "spsph::stress_particle_node_stage_lanes", Kokkos::RangePolicy<ExecSpace>(exec, 0, lanes.passes()),
      [=](const int p) {
        const V zero = {};
        const typename Lanes::Pass pass = lanes.pass(p);
        Real si[W][Dim][Dim];
        V acc[Dim], rho_i, ui[Dim];
        for (int l = 0; l < W; ++l) {  // lanes past the last node read it, never finish it
          const int i = pass.target[l];
          Real acc_l[Dim] = {};
          if (l < pass.lanes_in_use) terms.stress_sums(i, si[l], acc_l);
          for (int a = 0; a < Dim; ++a) {
            acc[a][l] = acc_l[a];
            ui[a][l] = velocity(i, a);
          }
          rho_i[l] = density(i);
        }
        for (int r = 0; r < pass.rows; ++r) {
          V dw[Dim], x[Dim];
          lanes.load_row(pass, r, x, dw);
          int j[W];
          lanes.load_neighbours(pass, r, j);
          auto of_neighbours = [&](const auto& field) {  // the neighbours' values, gathered lane by lane
            V v;
            for (int l = 0; l < W; ++l) v[l] = field(j[l]);
            return v;
          };
          V r2 = zero, u_dot_x = zero;
          for (int d = 0; d < Dim; ++d) r2 += x[d] * x[d];
          for (int d = 0; d < Dim; ++d)
            u_dot_x += (ui[d] - of_neighbours([&](int k) { return velocity(k, d); })) * x[d];
          const V rho_j = of_neighbours(density), m_j = of_neighbours(mass);
          const V pi = viscosity(u_dot_x, r2, rho_i, rho_j);
          const M has_pair = pass.has_pair(r);
          for (int a = 0; a < Dim; ++a) {
            const V acc_new = acc[a] - m_j * pi * dw[a];
            acc[a] = has_pair ? acc_new : acc[a];
          }
        }
        for (int l = 0; l < pass.lanes_in_use; ++l) {
          Real acc_l[Dim];
          for (int a = 0; a < Dim; ++a) acc_l[a] = acc[a][l];
          terms.finish(pass.first + l, si[l], acc_l);
        }
      });
}

}  // namespace spsph::detail
#endif
