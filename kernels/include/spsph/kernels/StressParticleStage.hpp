#pragma once
// The two loops of one Stress-Particle SPH RK4 stage (Section 4.9), each fusing a transfer with the
// rates that consume it, over pair data cached once per step (positions change only between steps):
//
//   stress_particle_node_stage  (per node i, over its stress-point neighbours j)
//     sigma_i = sum phi_ij sigma_j                         transfer, Eqs. (4.124)-(4.137)
//     zero-stress constraints on sigma_i                   (traction-free faces, symmetry)
//     du_i/dt = sum m_j (sigma_i / rho_i^2 + sigma_j / rho_j^2) . grad W_ij        Eq. (4.152)
//               [CSPM: (1/rho_i) sum V_j (sigma_j - sigma_i) . grad~W_ij]
//               - AV over node pairs + b - mu_d u_i
//   stress_particle_point_stage (per stress-point j, over its node neighbours i)
//     u_j = sum phi_ji u_i                                 transfer
//     (grad u)_j = sum V_i (u_i - u_j) grad(~)W_ji         Eq. (4.153)
//     dsigma_j/dt = Jaumann + material rate, deps_p/dt     (StressRate.hpp)
//
// The two loops read only stage inputs, so their order does not matter; each target is a gather
// (no atomics), so results are identical for any thread count. Same terms as the unfused reference
// loops of tests/reference/ (DirectInterpolation, StressParticleReferenceRates, UnfusedVelocityGradient)
// and StressRate, which TestStressParticleStage compares against.

#include <spsph/kernels/BoundaryPolicy.hpp>
#include <spsph/kernels/CspmCorrection.hpp>
#include <spsph/kernels/InterpolationWeights.hpp>
#include <spsph/kernels/MomentumRate.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/NodeConstraints.hpp>
#include <spsph/kernels/PairGradients.hpp>
#include <spsph/kernels/PairKernelCache.hpp>
#include <spsph/kernels/ParticleViews.hpp>
#include <spsph/kernels/StagePairCache.hpp>
#include <spsph/kernels/StressParticleStageLanes.hpp>
#include <spsph/kernels/StressRate.hpp>
#include <spsph/kernels/TransposedPairs.hpp>
#include <spsph/kernels/VelocityGradient.hpp>

#include <stdexcept>

namespace spsph {

/// Per-pair data of a fixed list: the transfer weight phi and the kernel gradient grad_i W_ij, raw
/// and (when a CSPM correction is given) corrected.
template <int Dim, class MemorySpace>
struct TransferPairCache {
  InterpolationWeights<MemorySpace> phi;
  Kokkos::View<Real* [Dim], Kokkos::LayoutRight, MemorySpace> grad_w;       // raw
  Kokkos::View<Real* [Dim], Kokkos::LayoutRight, MemorySpace> grad_w_cspm;  // corrected (= raw without CSPM)
};

namespace detail {
/// Sizes the gradient storage of `cache` for `pairs` (reallocated only when too small); without
/// CSPM the corrected gradients alias the raw ones.
template <int Dim, class MemorySpace>
void reserve_transfer_pair_cache(TransferPairCache<Dim, MemorySpace>& cache, std::size_t pairs, bool cspm) {
  using GradView = decltype(cache.grad_w);
  if (cache.grad_w.extent(0) < pairs)
    cache.grad_w = GradView(Kokkos::view_alloc("spsph::transfer_pairs.grad_w", Kokkos::WithoutInitializing), pairs);
  if (!cspm)
    cache.grad_w_cspm = cache.grad_w;
  else if (cache.grad_w_cspm.extent(0) < pairs || cache.grad_w_cspm.data() == cache.grad_w.data())
    cache.grad_w_cspm =
        GradView(Kokkos::view_alloc("spsph::transfer_pairs.grad_w_cspm", Kokkos::WithoutInitializing), pairs);
}
}  // namespace detail

/// Fills `cache` for `list` (storage reallocated only when too small); `phi` is stored as given.
template <class ExecSpace, int Dim, class MemorySpace, class Kernel>
void update_transfer_pair_cache(const ExecSpace& exec, const NeighbourList<MemorySpace>& list,
                                const VectorField<Dim, MemorySpace>& target_position,
                                const nondeduced_t<VectorField<Dim, MemorySpace>>& source_position,
                                const Kernel& kernel, const InterpolationWeights<MemorySpace>& phi,
                                const nondeduced_t<TensorField<Dim, MemorySpace>>& cspm_correction,
                                TransferPairCache<Dim, MemorySpace>& cache) {
  const bool cspm = cspm_correction.extent(0) != 0;
  cache.phi = phi;
  detail::reserve_transfer_pair_cache(cache, list.num_pairs(), cspm);
  const auto raw = cache.grad_w, corrected = cache.grad_w_cspm;
  Kokkos::parallel_for(
      "spsph::transfer_pair_cache", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()),
      KOKKOS_LAMBDA(const int i) {
        for (int k = list.begin(i); k < list.end(i); ++k) {
          const auto pair = pair_geometry<Dim>(target_position, i, source_position, list.neighbour(k));
          const auto dw = kernel.gradient(pair.xij, pair.r);
          const auto dwc = corrected_gradient<Dim>(dw, cspm_correction, i);
          for (int d = 0; d < Dim; ++d) {
            raw(k, d) = dw[d];
            if (cspm) corrected(k, d) = dwc[d];
          }
        }
      });
}

/// The whole per-step refresh of one transfer list: the weights of `method` into `phi` and the
/// kernel gradients into `cache`. For Shepard and Average it is one pass over the pairs (one
/// distance, W and grad W per pair), with the same arithmetic as compute_interpolation_weights
/// followed by update_transfer_pair_cache, so the results are bitwise equal; MLS needs its moment
/// matrices first and takes those two calls.
template <class ExecSpace, int Dim, class MemorySpace, class Kernel>
void refresh_transfer_pairs(const ExecSpace& exec, InterpolationMethod method, const NeighbourList<MemorySpace>& list,
                            const VectorField<Dim, MemorySpace>& target_position,
                            const nondeduced_t<VectorField<Dim, MemorySpace>>& source_position,
                            const nondeduced_t<ScalarField<MemorySpace>>& source_mass,
                            const nondeduced_t<ScalarField<MemorySpace>>& source_density, const Kernel& kernel,
                            const nondeduced_t<TensorField<Dim, MemorySpace>>& cspm_correction,
                            InterpolationWeights<MemorySpace>& phi_out, TransferPairCache<Dim, MemorySpace>& cache) {
  if (method == InterpolationMethod::Mls) {
    compute_interpolation_weights(exec, method, list, target_position, source_position, source_mass, source_density,
                                  kernel, phi_out);
    update_transfer_pair_cache(exec, list, target_position, source_position, kernel, phi_out, cspm_correction, cache);
    return;
  }
  const bool cspm = cspm_correction.extent(0) != 0;
  reserve_weights(phi_out, list.num_pairs());
  cache.phi = phi_out;
  detail::reserve_transfer_pair_cache(cache, list.num_pairs(), cspm);
  const auto phi = phi_out;
  const auto raw = cache.grad_w, corrected = cache.grad_w_cspm;
  const bool shepard = method == InterpolationMethod::Shepard;
  Kokkos::parallel_for(
      "spsph::refresh_transfer_pairs", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()),
      KOKKOS_LAMBDA(const int i) {
        Real sum = 0;
        for (int k = list.begin(i); k < list.end(i); ++k) {
          const int j = list.neighbour(k);
          const auto pair = pair_geometry<Dim>(target_position, i, source_position, j);
          phi(k) = unnormalised_weight(shepard, source_mass(j), source_density(j), kernel.value(pair.r));
          sum += phi(k);
          const auto dw = kernel.gradient(pair.xij, pair.r);
          const auto dwc = corrected_gradient<Dim>(dw, cspm_correction, i);
          for (int d = 0; d < Dim; ++d) {
            raw(k, d) = dw[d];
            if (cspm) corrected(k, d) = dwc[d];
          }
        }
        normalise_weights(list, phi, i, sum);
      });
}

/// refresh_transfer_pairs of a list and of its transpose (`transposed` and `slots` as
/// transpose_neighbour_list makes them, TransposedPairs.hpp) at once, for Shepard and Average weights: one distance, W
/// and grad W per pair instead of two. Pair k (target i, source j) of `list` also fills slot t = slots(k) of
/// `transposed` (target j, source i) with the unnormalised weight of source i and grad W_ji =
/// -grad W_ij; a second pass normalises the transposed rows. r_ji = r_ij exactly in floating point
/// ((a - b)^2 = (b - a)^2), so W and grad W = (dW/dr / r) x_ji are bitwise those of two
/// refresh_transfer_pairs calls, and so are both caches (TestTransposedPairs checks it).
template <class ExecSpace, int Dim, class MemorySpace, class Kernel>
void refresh_transfer_pairs_both_ways(
    const ExecSpace& exec, InterpolationMethod method, const NeighbourList<MemorySpace>& list,
    const NeighbourList<MemorySpace>& transposed, const IndexField<MemorySpace>& slots,
    const VectorField<Dim, MemorySpace>& target_position, const nondeduced_t<ScalarField<MemorySpace>>& target_mass,
    const nondeduced_t<ScalarField<MemorySpace>>& target_density,
    const nondeduced_t<VectorField<Dim, MemorySpace>>& source_position,
    const nondeduced_t<ScalarField<MemorySpace>>& source_mass,
    const nondeduced_t<ScalarField<MemorySpace>>& source_density, const Kernel& kernel,
    const nondeduced_t<TensorField<Dim, MemorySpace>>& target_cspm,
    const nondeduced_t<TensorField<Dim, MemorySpace>>& source_cspm, InterpolationWeights<MemorySpace>& phi_out,
    TransferPairCache<Dim, MemorySpace>& cache, InterpolationWeights<MemorySpace>& transposed_phi_out,
    TransferPairCache<Dim, MemorySpace>& transposed_cache) {
  if (method == InterpolationMethod::Mls)
    throw std::invalid_argument("refresh_transfer_pairs_both_ways: MLS weights need their moment matrices per list");
  const bool cspm = target_cspm.extent(0) != 0, transposed_cspm = source_cspm.extent(0) != 0;
  reserve_weights(phi_out, list.num_pairs());
  reserve_weights(transposed_phi_out, transposed.num_pairs());
  cache.phi = phi_out;
  transposed_cache.phi = transposed_phi_out;
  detail::reserve_transfer_pair_cache(cache, list.num_pairs(), cspm);
  detail::reserve_transfer_pair_cache(transposed_cache, transposed.num_pairs(), transposed_cspm);
  const auto phi = phi_out, phi_t = transposed_phi_out;
  const auto raw = cache.grad_w, corrected = cache.grad_w_cspm;
  const auto raw_t = transposed_cache.grad_w, corrected_t = transposed_cache.grad_w_cspm;
  const bool shepard = method == InterpolationMethod::Shepard;
  Kokkos::parallel_for(
      "spsph::refresh_transfer_pairs_both_ways", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()),
      KOKKOS_LAMBDA(const int i) {
        Real sum = 0;
        const Real mass_i = target_mass(i), density_i = target_density(i);
        for (int k = list.begin(i); k < list.end(i); ++k) {
          const int j = list.neighbour(k), t = slots(k);
          const auto pair = pair_geometry<Dim>(target_position, i, source_position, j);
          const Real w = kernel.value(pair.r);
          phi(k) = unnormalised_weight(shepard, source_mass(j), source_density(j), w);
          phi_t(t) = unnormalised_weight(shepard, mass_i, density_i, w);
          sum += phi(k);
          // x_ji as the transposed list's refresh forms it (the same zeros' signs); the compiler
          // evaluates the kernel's dW/dr / r of this r once for both gradients.
          Vec<Dim> xji;
          for (int d = 0; d < Dim; ++d) xji[d] = source_position(j, d) - target_position(i, d);
          const auto dw = kernel.gradient(pair.xij, pair.r);
          const auto dw_t = kernel.gradient(xji, pair.r);
          const auto dwc = corrected_gradient<Dim>(dw, target_cspm, i);
          const auto dwc_t = corrected_gradient<Dim>(dw_t, source_cspm, j);
          for (int d = 0; d < Dim; ++d) {
            raw(k, d) = dw[d];
            raw_t(t, d) = dw_t[d];
            if (cspm) corrected(k, d) = dwc[d];
            if (transposed_cspm) corrected_t(t, d) = dwc_t[d];
          }
        }
        normalise_weights(list, phi, i, sum);
      });
  Kokkos::parallel_for(
      "spsph::normalise_transposed_weights", Kokkos::RangePolicy<ExecSpace>(exec, 0, transposed.num_targets()),
      KOKKOS_LAMBDA(const int j) {
        Real sum = 0;  // in row order, as refresh_transfer_pairs sums
        for (int t = transposed.begin(j); t < transposed.end(j); ++t) sum += phi_t(t);
        normalise_weights(transposed, phi_t, j, sum);
      });
}

/// Artificial viscosity (Eqs. (4.70)-(4.73), with the sign erratum of MomentumRate.hpp) between
/// node i and its node neighbours, which carry the velocity: acc -= m_j Pi_ij grad W_ij over the
/// node -> node list's pairs with grad W != 0, in the list's order. `pairs` is a PairGradients
/// source (PairGradients.hpp: a PairKernelCache or a SlicedPairCache read as one), `params` the
/// stage's AV constants. The same operations as the Standard SPH stage loop's viscosity, and as
/// the loop over 8 or 4 nodes at a time (StressParticleStageLanes.hpp), so both give bitwise this.
template <int Dim, class List, class Pairs, class Velocities, class Scalars>
KOKKOS_INLINE_FUNCTION void accumulate_node_viscosity(const MomentumParameters<Dim>& params, const List& to_nodes,
                                                      const Pairs& pairs, const Velocities& node_velocity,
                                                      const Scalars& node_mass, const Scalars& node_density, int i,
                                                      Real (&acc)[Dim]) {
  const Real rho_i = node_density(i);
  const PairEntries entries = pairs.entries(to_nodes, i);
  for (int k = entries.first; k < entries.last; k += entries.step) {
    int j;
    Vec<Dim> xij, dw;
    Real r2;
    if (!pairs.load(to_nodes, i, k, j, xij, r2, dw)) continue;  // j = i, or beyond the support
    Real u_dot_x = 0;
    for (int d = 0; d < Dim; ++d) u_dot_x += (node_velocity(i, d) - node_velocity(j, d)) * xij[d];
    const Real pi = artificial_viscosity(u_dot_x, r2, params.smoothing_length, params.sound_speed, rho_i,
                                         node_density(j), params.av_alpha, params.av_beta);
    const Real m_j = node_mass(j);
    for (int a = 0; a < Dim; ++a) acc[a] -= m_j * pi * dw[a];
  }
}

namespace detail {

/// The node loop's terms of node i other than the AV over its node pairs:
///   stress_sums: sigma_i = sum phi_ij sigma_j with the zero-stress constraints (stored), and acc,
///     the momentum sum over its stress-point pairs, in one pass: node i's own stress enters only
///     through sum_j m_j grad W_ij (symmetric form) or sum_j V_j grad~W_ij (CSPM form), so it is
///     applied after the pass;
///   finish: the boundary's terms, the body force and damping, and the store.
/// Shared by the scalar node loop and the one over 8 or 4 nodes at a time.
template <int Dim, class MemorySpace, class StressView, class Boundary>
struct StressParticleNodeTerms {
  NeighbourList<MemorySpace> to_points;
  InterpolationWeights<MemorySpace> phi;
  Kokkos::View<Real* [Dim], Kokkos::LayoutRight, MemorySpace> grad_w;  // corrected with CSPM
  ScalarField<MemorySpace> sp_mass, sp_volume, sp_mass_over_density2;
  StressView sp_stress;
  NodeConstraints<Dim, MemorySpace> constraints;
  StressView node_stress;
  VectorField<Dim, MemorySpace> node_velocity;
  ScalarField<MemorySpace> node_density;
  VectorField<Dim, MemorySpace> acceleration;
  MomentumParameters<Dim> params, wall_params;  // wall_params: boundary pairs, symmetric form with AV
  Boundary boundary;

  KOKKOS_INLINE_FUNCTION void stress_sums(int i, Real (&si)[Dim][Dim], Real (&acc)[Dim]) const {
    constexpr int ncomp = StressLayout<Dim>::count;
    const bool cspm = params.cspm;
    // One pass: sigma_i = sum phi sigma_j; S = sum c_j grad W (c_j = m_j, or V_j with CSPM);
    // F = sum f_j sigma_j . grad W (f_j = m_j / rho_j^2, or V_j with CSPM).
    Real sigma[ncomp] = {};
    Real sum_grad[Dim] = {};
    Real sj[Dim][Dim];
    for (int a = 0; a < Dim; ++a) acc[a] = 0;
    for (int k = to_points.begin(i); k < to_points.end(i); ++k) {
      const int j = to_points.neighbour(k);
      for (int c = 0; c < ncomp; ++c) sigma[c] += phi(k) * sp_stress(j, c);
      const Real c_j = cspm ? sp_volume(j) : sp_mass(j);
      const Real f_j = cspm ? sp_volume(j) : sp_mass_over_density2(j);
      load_stress_matrix<Dim>(sp_stress, j, sj);
      for (int b = 0; b < Dim; ++b) sum_grad[b] += c_j * grad_w(k, b);
      for (int a = 0; a < Dim; ++a)
        for (int b = 0; b < Dim; ++b) acc[a] += f_j * sj[a][b] * grad_w(k, b);
    }
    if (constraints.any) {
      const std::uint32_t mask = constraints.zero_stress_mask(i);
      for (int c = 0; c < ncomp; ++c)
        if (mask & (1u << c)) sigma[c] = 0;
    }
    for (int c = 0; c < ncomp; ++c) node_stress(i, c) = sigma[c];
    load_stress_matrix<Dim>(node_stress, i, si);
    const Real rho_i = node_density(i);
    // Symmetric (4.152): sum m_j (si / rho_i^2 + sj / rho_j^2) . dW; CSPM: (1/rho_i) sum V_j (sj - si) . dW~.
    const Real self = cspm ? Real(-1) : 1 / (rho_i * rho_i), scale = cspm ? 1 / rho_i : Real(1);
    for (int a = 0; a < Dim; ++a) {
      Real own = 0;
      for (int b = 0; b < Dim; ++b) own += si[a][b] * sum_grad[b];
      acc[a] = scale * acc[a] + (cspm ? scale * self : self) * own;
    }
  }

  KOKKOS_INLINE_FUNCTION void finish(int i, const Real (&si)[Dim][Dim], Real (&acc)[Dim]) const {
    Vec<Dim> ui;
    for (int d = 0; d < Dim; ++d) ui[d] = node_velocity(i, d);
    boundary.node_momentum(wall_params, i, si, node_density(i), ui, acc);
    finish_acceleration<Dim>(params, ui, acc);
    for (int a = 0; a < Dim; ++a) acceleration(i, a) = acc[a];
  }
};

}  // namespace detail

/// Node loop of a stage: writes the transferred node stress (with the zero-stress constraints
/// applied) and the node acceleration: the momentum sum over the stress-point pairs
/// (StressParticleNodeTerms), the AV over the node pairs, the boundary and body forces.
/// `node_pairs` (the node -> node list's kernel data: a PairKernelCache, or a SlicedPairCache, over
/// which builds with SIMD lanes take the AV 8 or 4 nodes at a time) is only read when AV is on.
/// `points.volumes` must hold update_particle_volumes of points.mass and points.density (m_j / rho_j^2
/// and V_j per pair).
template <class ExecSpace, int Dim, class MemorySpace, class NodePairs, class StressView,
          class Boundary = NoBoundary<Dim>>
void stress_particle_node_stage(const ExecSpace& exec, const NeighbourList<MemorySpace>& to_points,
                                const TransferPairCache<Dim, MemorySpace>& pairs,
                                const NeighbourList<MemorySpace>& node_to_nodes, const NodePairs& node_pairs,
                                const MovingParticles<Dim, MemorySpace>& nodes,
                                const StressCarriers<StressView, MemorySpace>& points,
                                const NodeConstraints<Dim, MemorySpace>& constraints,
                                const MomentumParameters<Dim>& params, const StressView& node_stress,
                                const nondeduced_t<VectorField<Dim, MemorySpace>>& acceleration,
                                const Boundary& boundary = Boundary{}) {
  MomentumParameters<Dim> wall_params = params;  // boundary pairs: symmetric form with AV
  wall_params.cspm = false;
  const detail::StressParticleNodeTerms<Dim, MemorySpace, StressView, Boundary> terms{
      to_points,
      pairs.phi,
      params.cspm ? pairs.grad_w_cspm : pairs.grad_w,
      points.mass,
      points.volumes.volume,
      points.volumes.mass_over_density2,
      points.stress,
      constraints,
      node_stress,
      nodes.velocity,
      nodes.density,
      acceleration,
      params,
      wall_params,
      boundary};
  const bool use_av = params.av_alpha > 0 || params.av_beta > 0;
  const auto node_gradients = pair_gradients(node_pairs);
  if (use_av && !node_gradients.matches(node_to_nodes))
    throw std::invalid_argument("stress_particle_node_stage: the node pair cache does not match the node -> node list");
#if SPSPH_LANE_SIMD
  if constexpr (runs_on_host<ExecSpace>() && is_sliced_pair_cache<NodePairs>) {
    if (use_av) {
      detail::stress_particle_node_stage_lanes(exec, node_pairs, nodes, params, terms);
      return;
    }
  }
#endif
  const auto node_velocity = nodes.velocity;
  const auto node_mass = nodes.mass;
  const auto node_density = nodes.density;
  Kokkos::parallel_for(
      "spsph::stress_particle_node_stage", Kokkos::RangePolicy<ExecSpace>(exec, 0, node_velocity.extent(0)),
      KOKKOS_LAMBDA(const int i) {
        Real si[Dim][Dim], acc[Dim];
        terms.stress_sums(i, si, acc);
        if (use_av)
          accumulate_node_viscosity<Dim>(params, node_to_nodes, node_gradients, node_velocity, node_mass, node_density,
                                         i, acc);
        terms.finish(i, si, acc);
      });
}

/// Stress-point loop of a stage: writes the transferred stress-point velocity and the stress and
/// plastic-strain rates, in one pass over the node pairs: sum V_i (u_i - u_j) dW =
/// sum V_i u_i dW - u_j sum V_i dW, with V_i = node_volume(i) (update_particle_volumes of the
/// nodes' mass and stage density). The velocity gradient uses pairs.grad_w_cspm (the corrected
/// gradient when the cache was built with a CSPM correction).
template <class ExecSpace, int Dim, class MemorySpace, class Material, class StressView,
          class Boundary = NoBoundary<Dim>>
void stress_particle_point_stage(
    const ExecSpace& exec, const NeighbourList<MemorySpace>& to_nodes, const TransferPairCache<Dim, MemorySpace>& pairs,
    const MovingParticles<Dim, MemorySpace>& nodes, const nondeduced_t<ScalarField<MemorySpace>>& node_volume,
    const StressView& sp_stress, const nondeduced_t<ScalarField<MemorySpace>>& sp_plastic, const Material& material,
    Real time, const nondeduced_t<VectorField<Dim, MemorySpace>>& sp_velocity, const StressView& stress_rate,
    const nondeduced_t<ScalarField<MemorySpace>>& plastic_strain_rate, const Boundary& boundary = Boundary{}) {
  const auto node_velocity = nodes.velocity;
  const auto phi = pairs.phi;
  const auto grad_w = pairs.grad_w_cspm;
  Kokkos::parallel_for(
      "spsph::stress_particle_point_stage", Kokkos::RangePolicy<ExecSpace>(exec, 0, to_nodes.num_targets()),
      KOKKOS_LAMBDA(const int j) {
        Real u[Dim] = {}, sum_grad[Dim] = {}, grad[Dim][Dim] = {};
        for (int k = to_nodes.begin(j); k < to_nodes.end(j); ++k) {
          const int i = to_nodes.neighbour(k);
          const Real volume = node_volume(i);
          Real dw[Dim];
          for (int b = 0; b < Dim; ++b) {
            dw[b] = volume * grad_w(k, b);
            sum_grad[b] += dw[b];
          }
          for (int a = 0; a < Dim; ++a) {
            const Real ui = node_velocity(i, a);
            u[a] += phi(k) * ui;
            for (int b = 0; b < Dim; ++b) grad[a][b] += ui * dw[b];
          }
        }
        for (int a = 0; a < Dim; ++a) {
          sp_velocity(j, a) = u[a];
          for (int b = 0; b < Dim; ++b) grad[a][b] -= u[a] * sum_grad[b];
        }
        boundary.point_velocity_gradient(j, u, grad);
        Real eps_p_rate = 0;
        const SymTensor rate =
            constitutive_rate<Dim>(material, load_stress<Dim>(sp_stress, j), grad, sp_plastic(j), time, eps_p_rate);
        store_stress<Dim>(stress_rate, j, rate);
        plastic_strain_rate(j) = eps_p_rate;
      });
}

}  // namespace spsph
