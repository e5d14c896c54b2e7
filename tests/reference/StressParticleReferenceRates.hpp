#pragma once
// Test reference for Stress-Particle SPH (Section 4.9): the node acceleration as its own pass,
//   nodes: du_i/dt = sum_{j in stress-points} m_j (sigma_i / rho_i^2 + sigma_j / rho_j^2) . grad W_ij
//                    - sum_{k in nodes} m_k Pi_ik grad W_ik + b - mu_d u_i          Eq. (4.152)
// with sigma_i the stress interpolated from the stress-points (Eq. (4.151)), the owner-average
// transfer as two separate loops, and a TransferPairCache built in one call. The solver uses the
// fused loops of kernels/StressParticleStage.hpp; tests check them against these.

#include <spsph/kernels/MomentumRate.hpp>
#include <spsph/kernels/PairKernelCache.hpp>
#include <spsph/kernels/StressParticleStage.hpp>

namespace spsph {

/// `node_stress` holds the stress interpolated onto the nodes; `to_stress_points` lists each node's
/// stress-point neighbours, `to_nodes` its node neighbours (only read when AV is on). With
/// params.cspm the stress term takes the corrected difference form over the stress-points, with
/// `cspm_correction` the per-node A^-1 built from the stress-point neighbours (CspmCorrection.hpp).
template <class ExecSpace, int Dim, class MemorySpace, class Kernel, class StressView>
void compute_stress_particle_node_rates(
    const ExecSpace& exec, const NeighbourList<MemorySpace>& to_stress_points,
    const NeighbourList<MemorySpace>& to_nodes, const VectorField<Dim, MemorySpace>& node_position,
    const nondeduced_t<VectorField<Dim, MemorySpace>>& node_velocity,
    const nondeduced_t<ScalarField<MemorySpace>>& node_mass, const nondeduced_t<ScalarField<MemorySpace>>& node_density,
    const StressView& node_stress, const nondeduced_t<VectorField<Dim, MemorySpace>>& sp_position,
    const nondeduced_t<ScalarField<MemorySpace>>& sp_mass, const nondeduced_t<ScalarField<MemorySpace>>& sp_density,
    const StressView& sp_stress, const Kernel& kernel, const MomentumParameters<Dim>& params,
    const nondeduced_t<VectorField<Dim, MemorySpace>>& acceleration,
    const nondeduced_t<TensorField<Dim, MemorySpace>>& cspm_correction = {}) {
  MomentumParameters<Dim> stress_only = params;  // the stress term alone over node-stress-point pairs
  stress_only.av_alpha = stress_only.av_beta = 0;
  MomentumParameters<Dim> viscosity_only = params;  // AV alone over node-node pairs (zero stresses)
  viscosity_only.cspm = false;
  const bool use_av = params.av_alpha > 0 || params.av_beta > 0;
  PairKernelCache<Dim, MemorySpace> node_pairs;
  if (use_av) update_pair_kernel_cache(exec, to_nodes, node_position, node_position, kernel, node_pairs);
  Kokkos::parallel_for(
      "spsph::stress_particle_node_rates", Kokkos::RangePolicy<ExecSpace>(exec, 0, node_position.extent(0)),
      KOKKOS_LAMBDA(const int i) {
        Real si[Dim][Dim], sj[Dim][Dim];
        load_stress_matrix<Dim>(node_stress, i, si);
        const Real rho_i = node_density(i);
        Real acc[Dim] = {};
        Vec<Dim> none{};
        for (int k = to_stress_points.begin(i); k < to_stress_points.end(i); ++k) {
          const int j = to_stress_points.neighbour(k);
          const auto pair = pair_geometry<Dim>(node_position, i, sp_position, j);
          const auto dw = kernel.gradient(pair.xij, pair.r);
          load_stress_matrix<Dim>(sp_stress, j, sj);
          accumulate_momentum_pair<Dim>(stress_only, si, sj, rho_i, sp_density(j), sp_mass(j), none, pair.xij,
                                        pair.r * pair.r, dw, corrected_gradient<Dim>(dw, cspm_correction, i), acc);
        }
        if (use_av) {  // accumulate_momentum_pair with zero stresses over every node pair but j = i
          const Real zero[Dim][Dim] = {};
          for (int k = to_nodes.begin(i); k < to_nodes.end(i); ++k) {
            const int j = to_nodes.neighbour(k);
            if (j == i) continue;
            Vec<Dim> uij, xij, dw;
            Real r2 = 0;
            for (int d = 0; d < Dim; ++d) {
              uij[d] = node_velocity(i, d) - node_velocity(j, d);
              xij[d] = node_pairs.xij(k, d);
              dw[d] = node_pairs.grad_w(k, d);
              r2 += xij[d] * xij[d];
            }
            accumulate_momentum_pair<Dim>(viscosity_only, zero, zero, rho_i, node_density(j), node_mass(j), uij, xij,
                                          r2, dw, dw, acc);
          }
        }
        finish_acceleration<Dim>(params, node_velocity, i, acc);
        for (int a = 0; a < Dim; ++a) acceleration(i, a) = acc[a];
      });
}

/// Mean over each node's owned stress-points of a per-stress-point field (any component count).
/// Outside layouts number a node's stress-points contiguously: node i owns i*n .. i*n + n - 1.
template <class ExecSpace, class SourceView, class TargetView>
void average_owned(const ExecSpace& exec, int points_per_node, const SourceView& sp_field,
                   const TargetView& node_field) {
  const int ncomp = static_cast<int>(node_field.extent(1));
  Kokkos::parallel_for(
      "spsph::average_owned", Kokkos::RangePolicy<ExecSpace>(exec, 0, node_field.extent(0)),
      KOKKOS_LAMBDA(const int i) {
        for (int c = 0; c < ncomp; ++c) {
          Real sum = 0;
          for (int k = 0; k < points_per_node; ++k) sum += sp_field(i * points_per_node + k, c);
          node_field(i, c) = sum / points_per_node;
        }
      });
}

/// Owner-average transfer of the outside approach (Dyka's 1D scheme, Section 5.2): each
/// stress-point takes its owner node's velocity, and each node the mean stress of the stress-points
/// it owns (Eqs. (4.123)-(4.124) with the owner as the only "surrounding" particle).
template <class ExecSpace, int Dim, class MemorySpace, class StressView>
void transfer_by_owner(const ExecSpace& exec, const IndexField<MemorySpace>& owner, int points_per_node,
                       const VectorField<Dim, MemorySpace>& node_velocity,
                       const nondeduced_t<VectorField<Dim, MemorySpace>>& sp_velocity, const StressView& sp_stress,
                       const StressView& node_stress) {
  Kokkos::parallel_for(
      "spsph::owner_velocity", Kokkos::RangePolicy<ExecSpace>(exec, 0, sp_velocity.extent(0)),
      KOKKOS_LAMBDA(const int j) {
        for (int d = 0; d < Dim; ++d) sp_velocity(j, d) = node_velocity(owner(j), d);
      });
  average_owned(exec, points_per_node, sp_stress, node_stress);
}

/// A transfer pair cache built in one call (the solver reuses and refreshes its caches).
template <class ExecSpace, int Dim, class MemorySpace, class Kernel>
TransferPairCache<Dim, MemorySpace> make_transfer_pair_cache(
    const ExecSpace& exec, const NeighbourList<MemorySpace>& list, const VectorField<Dim, MemorySpace>& target_position,
    const nondeduced_t<VectorField<Dim, MemorySpace>>& source_position, const Kernel& kernel,
    const InterpolationWeights<MemorySpace>& phi, const nondeduced_t<TensorField<Dim, MemorySpace>>& cspm_correction) {
  TransferPairCache<Dim, MemorySpace> cache;
  update_transfer_pair_cache(exec, list, target_position, source_position, kernel, phi, cspm_correction, cache);
  return cache;
}

}  // namespace spsph
