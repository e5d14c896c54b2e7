#pragma once
// Rates of the weakly compressible water phase (thesis Sections 8.4.2, 8.4.5, 8.4.8): continuity
// density, pressure-gradient momentum with artificial viscosity, and the evolving density of the
// dummy nodes behind the walls (Dalrymple & Knio 2001).
//
//   drho_a/dt = -rho_a sum_b V_b (u_b - u_a) . grad_a W_ab,  V_b = m_b / rho_b^(w)     Eq. (8.38)
//   du_a/dt   = -sum_b (m_b / phi_w,b) (p_a / rho_a^2 + p_b / rho_b^2 + Pi_ab) grad_a W_ab + g
//                                                                                   Eq. (8.48)
// with rho^(w) = phi_w rho_w the partial density of the water (8.1) and Pi_ab Monaghan's viscous
// pressure (4.71) with the water's sound speed (L2802). The drag -R / rho^(w) is added by the
// soil-water coupling.
//
// Two deliberate departures from the printed equations (docs/two-phase.md):
//  - (8.38) prints (u_a - u_b) with the leading minus, the opposite sign to Chapter 4's (4.27);
//    with grad_a W_ab = (x_a - x_b) W'/r (4.16) compression must raise the density, so the
//    difference is (neighbour - self) as in (4.27).
//  - (8.47)-(8.48) print the volume m_a / rho_a^(w) of the particle itself, which is not a
//    quadrature of the neighbours and makes the pair forces unequal. We use the symmetric form
//    sum_b (m_b / phi_w,b)(p_a / rho_a^2 + p_b / rho_b^2): V_b rho_b (p_a / rho_a^2 + p_b / rho_b^2),
//    to first order the printed m_b / rho_b^(w) (p_a / rho_a + p_b / rho_b), and momentum
//    conserving for phi_w = 1.
//
// Optional, not in the thesis: density diffusion (delta-SPH, Molteni & Colagrossi 2009) with the
// hydrostatic correction of Fourtakas et al. (2019), which removes WCSPH's odd-even pressure noise:
//   D_a = delta h c0 sum_b V_b 2 (rho_b - rho_a - rho^H_ba) (x_b - x_a) . grad_a W_ab / r_ab^2,
//   rho^H_ba = rho_w0 ((1 - rho_w0 g . x_ab / B)^(1/gamma) - 1)
// the density difference hydrostatics puts between b and a, so that a still pool is not diffused
// (evaluated as a series, without pow's cancellation: core/materials/TaitHydrostaticDensity.hpp).
// Water pairs only (the dummies carry their own density). delta = 0 (the thesis) switches it off.
//
// Dummy nodes B (fixed, u_B = 0) carry their own density, evolved by the continuity equation over
// the water nodes around them, and the pressure of the equation of state (L2847, "the fluid
// continuity and pressure equations are solved on the dummy nodes"). They enter the water sums
// above like water nodes of volume m_B / rho_B with phi_w = 1. Their density is kept >= rho_w0
// (see clamp_dummy_density): a dummy under tension would pull water onto the wall.
//
// Every loop gathers over its target's pairs: deterministic for any thread count.

#include <spsph/core/Types.hpp>
#include <spsph/core/materials/TaitHydrostaticDensity.hpp>
#include <spsph/core/materials/TaitWater.hpp>
#include <spsph/kernels/MomentumRate.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/PairGradients.hpp>
#include <spsph/kernels/PairKernelCache.hpp>

namespace spsph {

/// The water nodes as the rate loops read them (stage state).
template <int Dim, class MemorySpace>
struct WaterParticles {
  VectorField<Dim, MemorySpace> velocity;
  ScalarField<MemorySpace> mass;
  ScalarField<MemorySpace> density;         // intrinsic rho_w
  ScalarField<MemorySpace> pressure;        // p_w = EOS(rho_w)
  ScalarField<MemorySpace> water_fraction;  // phi_w (1 without soil)
};

/// The water nodes' per-node source terms, one row each (48 bytes in 2D), packed once per stage by
/// pack_water_sources: the pair loop then reads one row per neighbour instead of six fields, and
/// divides only by pair quantities. The values are those the pair loop computed per pair before,
/// bit for bit.
template <int Dim, class MemorySpace>
struct WaterSourceRows {
  // Columns 0 .. Dim-1: u_b. An enum, not static members: a View's operator() takes its indices by
  // reference, which would odr-use a static member in device code.
  enum : int {
    kDensity = Dim,           ///< rho_b (intrinsic)
    kMass = Dim + 1,          ///< m_b / phi_w,b
    kVolume = Dim + 2,        ///< V_b = m_b / (phi_w,b rho_b)
    kPressureTerm = Dim + 3,  ///< p_b / rho_b^2
    kColumns = Dim + 4
  };
  Kokkos::View<Real* [kColumns], Kokkos::LayoutRight, MemorySpace> rows;
};

/// Fills `sources` (resized to the nodes' count where needed) from the stage state of `water`.
template <class ExecSpace, int Dim, class MemorySpace>
void pack_water_sources(const ExecSpace& exec, const WaterParticles<Dim, MemorySpace>& water,
                        WaterSourceRows<Dim, MemorySpace>& sources) {
  using Rows = WaterSourceRows<Dim, MemorySpace>;
  const std::size_t n = water.density.extent(0);
  if (sources.rows.extent(0) != n) sources.rows = decltype(sources.rows)("spsph::water_source_rows", n);
  const auto rows = sources.rows;
  const auto velocity = water.velocity;
  const auto mass = water.mass;
  const auto density = water.density;
  const auto pressure = water.pressure;
  const auto fraction = water.water_fraction;
  Kokkos::parallel_for(
      "spsph::pack_water_sources", Kokkos::RangePolicy<ExecSpace>(exec, 0, n), KOKKOS_LAMBDA(const int b) {
        const Real rho = density(b), mass_b = mass(b) / fraction(b);
        for (int d = 0; d < Dim; ++d) rows(b, d) = velocity(b, d);
        rows(b, Rows::kDensity) = rho;
        rows(b, Rows::kMass) = mass_b;
        rows(b, Rows::kVolume) = mass_b / rho;
        rows(b, Rows::kPressureTerm) = pressure(b) / (rho * rho);
      });
}

/// The dummy nodes seen from the water: the water -> dummy pairs and the dummies' own density and
/// pressure. Inactive without walls.
template <int Dim, class MemorySpace>
struct WaterWallSources {
  bool active = false;
  NeighbourList<MemorySpace> list;          // water node -> dummy nodes
  PairKernelCache<Dim, MemorySpace> pairs;  // x_aB, grad_a W_aB of `list`
  ScalarField<MemorySpace> mass, density, pressure;
};

/// The momentum constants of a stage: AV with the water's sound speed, and the body force.
template <int Dim>
struct WaterMomentumParameters {
  Real av_alpha = 0, av_beta = 0;
  Real sound_speed = 0;  // c in the AV [m/s]
  Real smoothing_length = 0;
  Vec<Dim> body_force{};
  Real density_diffusion = 0;  // delta [-]; 0: none (the thesis)
  TaitWater water{};           // c0, rho_w0, B and gamma of the diffusion term
};

/// The density-diffusion term of pair (a, b) (Fourtakas-corrected delta-SPH, see above): its
/// contribution to drho_a/dt. `hydrostatic` = TaitHydrostaticDensity::of(params.water) (once per
/// loop), `volume_b` = m_b / rho_b^(w), x_ab = x_a - x_b, `dw` = grad_a W_ab.
template <int Dim>
KOKKOS_INLINE_FUNCTION Real density_diffusion_pair(const WaterMomentumParameters<Dim>& params,
                                                   const TaitHydrostaticDensity& hydrostatic, Real rho_a, Real rho_b,
                                                   Real volume_b, const Real* xab, const Real* dw) {
  Real x_dot_dw = 0, r2 = 0, g_dot_x = 0;
  for (int d = 0; d < Dim; ++d) {
    x_dot_dw += xab[d] * dw[d];
    r2 += xab[d] * xab[d];
    g_dot_x += params.body_force[d] * xab[d];
  }
  const Real h = params.smoothing_length;
  return params.density_diffusion * h * params.water.sound_speed * volume_b * 2 *
         (rho_b - rho_a - hydrostatic(g_dot_x)) * (-x_dot_dw) / (r2 + Real(0.01) * h * h);
}

/// p = EOS(rho) for every particle of `density`.
template <class ExecSpace, class MemorySpace>
void compute_water_pressure(const ExecSpace& exec, const TaitWater& water, const ScalarField<MemorySpace>& density,
                            const nondeduced_t<ScalarField<MemorySpace>>& pressure) {
  Kokkos::parallel_for(
      "spsph::water_pressure", Kokkos::RangePolicy<ExecSpace>(exec, 0, density.extent(0)),
      KOKKOS_LAMBDA(const int i) { pressure(i) = water.pressure(density(i)); });
}

/// One pair's terms for water node a: the continuity sum and the momentum (pressure + AV).
/// `pressure_term_a` = p_a / rho_a^2, `pressure_term_b` = p_b / rho_b^2, `volume_b` = m_b / rho_b^(w),
/// `mass_b` = m_b / phi_w,b; u_ab = u_a - u_b.
template <int Dim>
KOKKOS_INLINE_FUNCTION void accumulate_water_pair(const WaterMomentumParameters<Dim>& params, Real rho_a,
                                                  Real pressure_term_a, Real rho_b, Real pressure_term_b, Real volume_b,
                                                  Real mass_b, const Vec<Dim>& uab, const Real* xab, const Real* dw,
                                                  Real& divergence, Real (&acc)[Dim]) {
  Real u_dot_dw = 0, u_dot_x = 0, r2 = 0;
  for (int d = 0; d < Dim; ++d) {
    u_dot_dw += uab[d] * dw[d];
    u_dot_x += uab[d] * xab[d];
    r2 += xab[d] * xab[d];
  }
  divergence += volume_b * u_dot_dw;  // sum_b V_b (u_a - u_b) . grad W = -(div u)_a
  Real factor = pressure_term_a + pressure_term_b;
  if (params.av_alpha > 0 || params.av_beta > 0)
    factor += artificial_viscosity(u_dot_x, r2, params.smoothing_length, params.sound_speed, rho_a, rho_b,
                                   params.av_alpha, params.av_beta);
  for (int d = 0; d < Dim; ++d) acc[d] -= mass_b * factor * dw[d];
}

/// Acceleration and density rate of every water node, Eqs. (8.38), (8.48): water pairs from
/// `list` (with `pairs` its kernel data), dummy pairs from `walls`. `sources` is scratch space for
/// pack_water_sources (kept by the caller between stages so that it is allocated once).
template <class ExecSpace, int Dim, class MemorySpace>
void compute_water_rates(const ExecSpace& exec, const NeighbourList<MemorySpace>& list,
                         const PairKernelCache<Dim, MemorySpace>& pairs, const WaterParticles<Dim, MemorySpace>& water,
                         const WaterWallSources<Dim, MemorySpace>& walls, const WaterMomentumParameters<Dim>& params,
                         WaterSourceRows<Dim, MemorySpace>& sources,
                         const nondeduced_t<VectorField<Dim, MemorySpace>>& acceleration,
                         const nondeduced_t<ScalarField<MemorySpace>>& density_rate) {
  using Rows = WaterSourceRows<Dim, MemorySpace>;
  pack_water_sources(exec, water, sources);
  const auto rows = sources.rows;
  const auto hydrostatic = TaitHydrostaticDensity::of(params.water);
  const CachedPairGradients<Dim, MemorySpace> water_pairs{pairs}, wall_pairs{walls.pairs};
  Kokkos::parallel_for(
      "spsph::water_rates", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()), KOKKOS_LAMBDA(const int a) {
        const Real rho_a = rows(a, Rows::kDensity), pressure_term_a = rows(a, Rows::kPressureTerm);
        Real acc[Dim] = {};
        Real divergence = 0, diffusion = 0;
        int b;
        Vec<Dim> xab, dw;
        Real r2;
        // Entries with grad W = 0 (b = a, the Verlet skin) are skipped: all their terms are zeros.
        for (int k = list.begin(a); k < list.end(a); ++k) {
          if (!water_pairs.load(list, a, k, b, xab, r2, dw)) continue;
          Vec<Dim> uab;
          for (int d = 0; d < Dim; ++d) uab[d] = rows(a, d) - rows(b, d);
          const Real rho_b = rows(b, Rows::kDensity), volume_b = rows(b, Rows::kVolume);
          accumulate_water_pair<Dim>(params, rho_a, pressure_term_a, rho_b, rows(b, Rows::kPressureTerm), volume_b,
                                     rows(b, Rows::kMass), uab, xab.data(), dw.data(), divergence, acc);
          if (params.density_diffusion > 0)
            diffusion +=
                density_diffusion_pair<Dim>(params, hydrostatic, rho_a, rho_b, volume_b, xab.data(), dw.data());
        }
        if (walls.active)
          for (int k = walls.list.begin(a); k < walls.list.end(a); ++k) {
            if (!wall_pairs.load(walls.list, a, k, b, xab, r2, dw)) continue;
            Vec<Dim> uab;
            for (int d = 0; d < Dim; ++d) uab[d] = rows(a, d);  // u_B = 0
            const Real m_b = walls.mass(b), rho_b = walls.density(b);
            accumulate_water_pair<Dim>(params, rho_a, pressure_term_a, rho_b, walls.pressure(b) / (rho_b * rho_b),
                                       m_b / rho_b, m_b, uab, xab.data(), dw.data(), divergence, acc);
          }
        density_rate(a) = rho_a * divergence + diffusion;
        for (int d = 0; d < Dim; ++d) acceleration(a, d) = acc[d] + params.body_force[d];
      });
}

/// Density rate of every dummy node, Eq. (8.38) over the water nodes around it (u_B = 0):
/// drho_B/dt = -rho_B sum_a V_a u_a . grad_B W_Ba. `list` maps dummies to water nodes, `pairs` its
/// kernel data (gradients with respect to the dummy).
template <class ExecSpace, int Dim, class MemorySpace>
void compute_dummy_density_rate(const ExecSpace& exec, const NeighbourList<MemorySpace>& list,
                                const PairKernelCache<Dim, MemorySpace>& pairs,
                                const WaterParticles<Dim, MemorySpace>& water,
                                const ScalarField<MemorySpace>& dummy_density,
                                const nondeduced_t<ScalarField<MemorySpace>>& density_rate) {
  const auto velocity = water.velocity;
  const auto mass = water.mass;
  const auto density = water.density;
  const auto fraction = water.water_fraction;
  Kokkos::parallel_for(
      "spsph::dummy_density_rate", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()),
      KOKKOS_LAMBDA(const int b) {
        Real divergence = 0;  // sum_a V_a (u_B - u_a) . grad_B W
        for (int k = list.begin(b); k < list.end(b); ++k) {
          const int a = list.neighbour(k);
          Real u_dot_dw = 0;
          for (int d = 0; d < Dim; ++d) u_dot_dw -= velocity(a, d) * pairs.grad_w(k, d);
          divergence += mass(a) / (fraction(a) * density(a)) * u_dot_dw;
        }
        density_rate(b) = dummy_density(b) * divergence;
      });
}

/// Keeps dummy densities at or above rho_w0 (no tension at a wall): as in DualSPHysics' dynamic
/// boundaries, a dummy that water moves away from would otherwise suck water onto the wall.
template <class ExecSpace, class MemorySpace>
void clamp_dummy_density(const ExecSpace& exec, const ScalarField<MemorySpace>& density, Real reference_density) {
  Kokkos::parallel_for(
      "spsph::clamp_dummy_density", Kokkos::RangePolicy<ExecSpace>(exec, 0, density.extent(0)),
      KOKKOS_LAMBDA(const int b) {
        if (density(b) < reference_density) density(b) = reference_density;
      });
}

}  // namespace spsph
