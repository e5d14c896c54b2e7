#pragma once
// The continuity density of a Stress-Particle SPH phase (method.density = "continuity"; in a
// two-phase soil it is how phi_s = rho^(s) / rho_s evolves, Eq. (8.34) times rho_s).
//
// The velocity lives on the nodes, so the nodes carry the density and its rate, from their node
// neighbours k (and dummy nodes B) in the difference form of Ch. 4, Eq. (4.27):
//
//   d rho_i / dt = -rho_i [ sum_k V_k (u_k - u_i) . grad_i W_ik + sum_B V_B (u_B - u_i) . grad_i W_iB ]
//
// V = m / rho. Eqs. (8.33)-(8.34) print (u_i - u_k) under a leading minus: the opposite sign
// (erratum, spec 1.5), with which compression would lower phi_s. The dummy term is the trace of
// the wall's velocity-gradient term, so a Stress-Particle soil next to a wall sees the same
// divergence as a Standard SPH one.
//
// The stress-points carry no velocity of their own. Their density follows the nodes: an outside
// stress-point takes its node's ("the volume fraction of each stress-point ... is assumed to be
// equal to the volume fraction of its corresponding node", thesis Section 8.4.4); an inside one,
// which has no node, the nodes' density interpolated with the velocity-transfer weights.
//
// Both loops are gathers over fixed pair data: deterministic for any thread count.

#include <spsph/core/Types.hpp>
#include <spsph/kernels/InterpolationWeights.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/PairGradients.hpp>

#include <stdexcept>

namespace spsph {

/// d rho_i / dt of every node over its node -> node pairs with grad W != 0, in the list's order
/// (`pairs`: a PairKernelCache or a SlicedPairCache, read through pair_gradients, PairGradients.hpp;
/// a pair with grad W = 0 would add a zero, which cannot change a sum that starts at +0);
/// `boundary.point_velocity_gradient(i, u_i, grad)` adds the dummy nodes' terms (NoBoundary: none).
template <class ExecSpace, int Dim, class MemorySpace, class Pairs, class Boundary>
void node_continuity_density_rate(const ExecSpace& exec, const NeighbourList<MemorySpace>& node_to_nodes,
                                  const Pairs& pairs, const VectorField<Dim, MemorySpace>& velocity,
                                  const nondeduced_t<ScalarField<MemorySpace>>& mass,
                                  const nondeduced_t<ScalarField<MemorySpace>>& density, const Boundary& boundary,
                                  const nondeduced_t<ScalarField<MemorySpace>>& density_rate) {
  const auto gradients = pair_gradients(pairs);
  if (!gradients.matches(node_to_nodes))
    throw std::invalid_argument("node_continuity_density_rate: the pair cache does not match the node -> node list");
  Kokkos::parallel_for(
      "spsph::node_continuity_density_rate", Kokkos::RangePolicy<ExecSpace>(exec, 0, node_to_nodes.num_targets()),
      KOKKOS_LAMBDA(const int i) {
        Real u_i[Dim];
        for (int d = 0; d < Dim; ++d) u_i[d] = velocity(i, d);
        Real divergence = 0;
        const PairEntries entries = gradients.entries(node_to_nodes, i);
        for (int k = entries.first; k < entries.last; k += entries.step) {
          int j;
          Vec<Dim> xij, dw;
          Real r2;
          if (!gradients.load(node_to_nodes, i, k, j, xij, r2, dw)) continue;
          const Real volume = mass(j) / density(j);
          for (int d = 0; d < Dim; ++d) divergence += volume * (velocity(j, d) - u_i[d]) * dw[d];
        }
        Real wall[Dim][Dim] = {};
        boundary.point_velocity_gradient(i, u_i, wall);
        for (int d = 0; d < Dim; ++d) divergence += wall[d][d];
        density_rate(i) = -density(i) * divergence;
      });
}

/// rho_j of every stress-point from the node densities: its owner's (outside approach), or
/// sum_k phi_jk rho_k over its node neighbours (inside approach: owner < 0), with the stress-point
/// -> node transfer weights `phi` of `point_to_nodes`. A stress-point with no node neighbour keeps
/// the density it has (no node sees it either).
template <class ExecSpace, class MemorySpace>
void stress_point_density_from_nodes(const ExecSpace& exec, const NeighbourList<MemorySpace>& point_to_nodes,
                                     const InterpolationWeights<MemorySpace>& phi, const IndexField<MemorySpace>& owner,
                                     const nondeduced_t<ScalarField<MemorySpace>>& node_density,
                                     const nondeduced_t<ScalarField<MemorySpace>>& point_density) {
  Kokkos::parallel_for(
      "spsph::stress_point_density_from_nodes", Kokkos::RangePolicy<ExecSpace>(exec, 0, point_density.extent(0)),
      KOKKOS_LAMBDA(const int j) {
        if (owner(j) >= 0) {
          point_density(j) = node_density(owner(j));
          return;
        }
        if (point_to_nodes.end(j) == point_to_nodes.begin(j)) return;
        Real rho = 0;
        for (int k = point_to_nodes.begin(j); k < point_to_nodes.end(j); ++k)
          rho += phi(k) * node_density(point_to_nodes.neighbour(k));
        point_density(j) = rho;
      });
}

}  // namespace spsph
