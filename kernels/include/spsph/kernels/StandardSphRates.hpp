#pragma once
// Both pair sums of a Standard SPH stage in one pass over each node's neighbours: the velocity
// gradient (Eq. (4.18), for F_2) and the acceleration (Eq. (4.37) + AV + forces, F_1). Both depend
// only on the stage state (u_s, sigma_s), so one traversal serves both: the positions, distance,
// kernel gradient and CSPM correction of each pair are evaluated once instead of twice. The terms
// are the same device functions as in VelocityGradient.hpp and MomentumRate.hpp. Pair geometry and
// kernel gradients come from a PairKernelCache filled once per step.

#include <spsph/kernels/BoundaryPolicy.hpp>
#include <spsph/kernels/MomentumRate.hpp>
#include <spsph/kernels/PairKernelCache.hpp>
#include <spsph/kernels/ParticleViews.hpp>
#include <spsph/kernels/VelocityGradient.hpp>

namespace spsph {

/// `nodes`: the stage velocity, mass and density; `stress` the stage stress; `rates` receives the
/// velocity gradient and acceleration; `boundary` adds its terms per node (BoundaryPolicy.hpp).
template <class ExecSpace, int Dim, class MemorySpace, class StressView, class Boundary = NoBoundary<Dim>>
void compute_standard_sph_rates(const ExecSpace& exec, const NeighbourList<MemorySpace>& list,
                                const PairKernelCache<Dim, MemorySpace>& pairs,
                                const MovingParticles<Dim, MemorySpace>& nodes, const StressView& stress,
                                const MomentumParameters<Dim>& params,
                                const nondeduced_t<TensorField<Dim, MemorySpace>>& cspm_correction,
                                const NodeRates<Dim, MemorySpace>& rates, const Boundary& boundary = Boundary{}) {
  MomentumParameters<Dim> wall_params = params;  // boundary pairs: symmetric form (sigma_B = sigma_i)
  wall_params.cspm = false;
  const auto velocity = nodes.velocity;
  const auto mass = nodes.mass;
  const auto density = nodes.density;
  const auto velocity_gradient = rates.velocity_gradient;
  const auto acceleration = rates.acceleration;
  Kokkos::parallel_for(
      "spsph::standard_sph_rates", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()),
      KOKKOS_LAMBDA(const int i) {
        Real si[Dim][Dim], sj[Dim][Dim];
        load_stress_matrix<Dim>(stress, i, si);
        const Real rho_i = density(i);
        Real acc[Dim] = {};
        Real grad[Dim][Dim] = {};
        for (int k = list.begin(i); k < list.end(i); ++k) {
          const int j = list.neighbour(k);
          if (j == i) continue;  // no contribution: grad W(0) = 0 and u_i - u_i = 0
          Vec<Dim> xij, dw;
          Real r2 = 0;
          for (int d = 0; d < Dim; ++d) {
            xij[d] = pairs.xij(k, d);
            dw[d] = pairs.grad_w(k, d);
            r2 += xij[d] * xij[d];
          }
          const auto dwc = corrected_gradient<Dim>(dw, cspm_correction, i);
          const Real rho_j = density(j), m_j = mass(j);
          Vec<Dim> uij, uji;
          for (int d = 0; d < Dim; ++d) {
            uij[d] = velocity(i, d) - velocity(j, d);
            uji[d] = -uij[d];
          }
          accumulate_velocity_gradient_pair<Dim>(m_j / rho_j, uji, dwc, grad);
          load_stress_matrix<Dim>(stress, j, sj);
          accumulate_momentum_pair<Dim>(params, si, sj, rho_i, rho_j, m_j, uij, xij, r2, dw, dwc, acc);
        }
        Vec<Dim> ui;
        for (int d = 0; d < Dim; ++d) ui[d] = velocity(i, d);
        boundary.node_terms(wall_params, i, si, rho_i, ui, acc, grad);
        finish_acceleration<Dim>(params, velocity, i, acc);
        for (int a = 0; a < Dim; ++a) {
          acceleration(i, a) = acc[a];
          for (int b = 0; b < Dim; ++b) velocity_gradient(i, a, b) = grad[a][b];
        }
      });
}

}  // namespace spsph
