#pragma once
// Both pair sums of a Standard SPH stage in one pass over each node's neighbours: the velocity
// gradient (Eq. (4.18), for F_2) and the acceleration (Eq. (4.37) + AV + forces, F_1), and,
// optionally, the node's stress rate from that gradient (Eqs. (4.39), (4.48)). Both depend
// only on the stage state (u_s, sigma_s), so one traversal serves both: the positions, distance,
// kernel gradient and CSPM correction of each pair are evaluated once instead of twice. The terms
// are those of VelocityGradient.hpp and MomentumRate.hpp, written out on the packed source rows of
// StandardSphSources.hpp (one row gathered per pair, no division per pair but the viscosity's).
// Pair geometry and kernel gradients come from a PairGradients source (PairGradients.hpp): a
// PairKernelCache filled once per step, or evaluated in place. With the artificial stress
// (ArtificialStressPairs), its pair term (4.82) is summed in the same pass.

#include <spsph/kernels/ArtificialStress.hpp>
#include <spsph/kernels/BoundaryPolicy.hpp>
#include <spsph/kernels/MomentumRate.hpp>
#include <spsph/kernels/PairGradients.hpp>
#include <spsph/kernels/PairKernelCache.hpp>
#include <spsph/kernels/ParticleViews.hpp>
#include <spsph/kernels/StandardSphRatesLanes.hpp>
#include <spsph/kernels/StandardSphSources.hpp>
#include <spsph/kernels/StressRate.hpp>
#include <spsph/kernels/VelocityGradient.hpp>

#include <stdexcept>
#include <string>
#include <type_traits>

namespace spsph {

namespace detail {

/// What the stage loop does for node i once its pair sums acc and grad are complete: the boundary
/// terms, the body force and damping, the stores, and the node's stress, plastic strain and density
/// rates from its velocity gradient. Shared by the scalar loop and the loop over 8 or 4 targets at once.
template <int Dim, class MemorySpace, class StressView, class Boundary, class StressRates>
struct StandardSphNodeFinish {
  MomentumParameters<Dim> params;
  MomentumParameters<Dim> wall_params;  // boundary pairs: symmetric form (sigma_B = sigma_i)
  StressView stress;
  Boundary boundary;
  VectorField<Dim, MemorySpace> acceleration;
  TensorField<Dim, MemorySpace> velocity_gradient;  // empty: not stored
  StressRates stress_rates;

  KOKKOS_INLINE_FUNCTION void operator()(int i, Real rho_i, const Vec<Dim>& ui, Real (&acc)[Dim],
                                         Real (&grad)[Dim][Dim]) const {
    Real si[Dim][Dim];
    load_stress_matrix<Dim>(stress, i, si);
    boundary.node_terms(wall_params, i, si, rho_i, ui, acc, grad);
    finish_acceleration<Dim>(params, ui, acc);
    for (int a = 0; a < Dim; ++a) acceleration(i, a) = acc[a];
    if (velocity_gradient.extent(0) > 0)
      for (int a = 0; a < Dim; ++a)
        for (int b = 0; b < Dim; ++b) velocity_gradient(i, a, b) = grad[a][b];
    stress_rates(i, grad);  // the node's stress, plastic strain and density rates, if asked for
  }
};

/// The loop of compute_standard_sph_rates for one form: Cspm (the corrected gradient and the
/// difference form of the stress divergence, Section 4.6) is a compile-time choice, so the pair
/// loop carries no per-pair test of it (with the AV test dropped too: bench/README's A/B).
template <bool Cspm, class ExecSpace, int Dim, class MemorySpace, class Pairs, class StressView, class Boundary,
          class ArtificialStress, class StressRates>
void standard_sph_rates_loop(const ExecSpace& exec, const NeighbourList<MemorySpace>& list, const Pairs& pairs,
                             const StandardSphSources<Dim, MemorySpace>& sources, const StressView& stress,
                             const MomentumParameters<Dim>& params,
                             const TensorField<Dim, MemorySpace>& cspm_correction,
                             const NodeRates<Dim, MemorySpace>& rates, const Boundary& boundary,
                             const ArtificialStress& artificial_stress, const StressRates& stress_rates) {
  using S = StandardSphSources<Dim, MemorySpace>;
  MomentumParameters<Dim> wall_params = params;
  wall_params.cspm = false;
  const StandardSphNodeFinish<Dim, MemorySpace, StressView, Boundary, StressRates> finish{
      params, wall_params, stress, boundary, rates.acceleration, rates.velocity_gradient, stress_rates};
#if SPSPH_LANE_SIMD
  if constexpr (runs_on_host<ExecSpace>() && std::is_same_v<Pairs, SlicedPairGradients<Dim, MemorySpace>>) {
    standard_sph_pair_sums_lanes<Cspm>(exec, pairs.cache, sources, params, cspm_correction, artificial_stress, finish);
    return;
  }
#endif
  const auto rows = sources.rows;
  // Inside the loop, Cspm itself (not a constexpr local: nvcc would take that for a capture in
  // an `if constexpr`) selects grad~W for both gradients and CSPM's stress divergence.
  Kokkos::parallel_for(
      "spsph::standard_sph_rates", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()),
      KOKKOS_LAMBDA(const int i) {
        const ArtificialStress& as_pairs = artificial_stress;  // nvcc: no first capture inside `if constexpr`
        Real ti[Dim][Dim], tj[Dim][Dim], ci[Dim][Dim], ri[Dim][Dim] = {};
        load_packed_stress<Dim>(rows, i, S::stress, ti);
        bool ri_zero = true;
        if constexpr (ArtificialStress::active) {
          load_packed_stress<Dim>(rows, i, S::artificial_stress, ri);
          for (int a = 0; a < Dim; ++a)
            for (int b = 0; b < Dim; ++b) ri_zero = ri_zero && ri[a][b] == 0;
        }
        const Real rho_i = rows(i, S::density), inv_rho_i = 1 / rho_i;
        Vec<Dim> ui;
        for (int d = 0; d < Dim; ++d) ui[d] = rows(i, S::velocity + d);
        for (int a = 0; a < Dim; ++a)
          for (int b = 0; b < Dim; ++b) ci[a][b] = Cspm ? cspm_correction(i, a, b) : Real(a == b);
        Real acc[Dim] = {};
        Real grad[Dim][Dim] = {};
        const PairEntries entries = pairs.entries(list, i);
        for (int k = entries.first; k < entries.last; k += entries.step) {
          int j;
          Vec<Dim> xij, dw, dwc, uij;
          Real r2;
          if (!pairs.load(list, i, k, j, xij, r2, dw)) continue;  // j = i, or beyond the support
          for (int d = 0; d < Dim; ++d) uij[d] = ui[d] - rows(j, S::velocity + d);
          for (int b = 0; b < Dim; ++b) {  // Eq. (4.79): grad~W = grad W . L_i
            dwc[b] = Cspm ? Real(0) : dw[b];
            if (Cspm)
              for (int c = 0; c < Dim; ++c) dwc[b] += dw[c] * ci[c][b];
          }
          const Real m_j = rows(j, S::mass), v_j = rows(j, S::volume);
          Vec<Dim> uji;
          for (int d = 0; d < Dim; ++d) uji[d] = -uij[d];
          accumulate_velocity_gradient_pair<Dim>(v_j, uji, dwc, grad);  // Eq. (4.18)
          load_packed_stress<Dim>(rows, j, S::stress, tj);
          if constexpr (Cspm) {  // CSPM's difference form of the stress divergence
            const Real factor = v_j * inv_rho_i;
            for (int a = 0; a < Dim; ++a)
              for (int b = 0; b < Dim; ++b) acc[a] += factor * (tj[a][b] - ti[a][b]) * dwc[b];
          } else {  // Eq. (4.37) with t = sigma / rho^2
            for (int a = 0; a < Dim; ++a)
              for (int b = 0; b < Dim; ++b) acc[a] += m_j * (ti[a][b] + tj[a][b]) * dw[b];
          }
          {  // Eqs. (4.70)-(4.73), with the sign erratum of MomentumRate.hpp. Without a test on
             // alpha, beta > 0: Pi = 0 exactly for alpha = beta = 0; together with the per-form
             // loop, dropping the test measured 6-18 % faster on a cohesive collapse (bench/README)
            Real u_dot_x = 0;
            for (int d = 0; d < Dim; ++d) u_dot_x += uij[d] * xij[d];
            const Real pi = artificial_viscosity(u_dot_x, r2, params.smoothing_length, params.sound_speed, rho_i,
                                                 rows(j, S::density), params.av_alpha, params.av_beta);
            for (int a = 0; a < Dim; ++a) acc[a] -= m_j * pi * dw[a];
          }
          if constexpr (ArtificialStress::active) {  // Eq. (4.82), skipped when both are in compression
            Real rsum[Dim][Dim];
            bool zero = ri_zero;
            for (int a = 0; a < Dim; ++a)
              for (int b = 0; b < Dim; ++b) {
                const Real rj = rows(j, S::artificial_stress + packed_stress_index<Dim>(a, b));
                rsum[a][b] = ri[a][b] + rj;
                zero = zero && rj == 0;
              }
            if (!zero) as_pairs.accumulate(r2, rsum, m_j, dw, acc);
          }
        }
        (void)as_pairs;
        finish(i, rho_i, ui, acc, grad);
      });
}

}  // namespace detail

/// `sources`: the stage velocity, mass, density and stress term of every node, packed by
/// pack_standard_sph_sources (with difference_form = params.cspm); `stress` the stage stress (the
/// boundary terms use node i's own); `rates` receives the acceleration and, unless its View is
/// empty (node_rates(acceleration)), the velocity gradient;
/// `boundary` adds its terms per node (BoundaryPolicy.hpp); `stress_rates` (ParticleStressRates,
/// StressRate.hpp), when given, computes each node's stress, plastic strain and density rates from
/// the velocity gradient just summed, instead of a separate compute_stress_rate pass (one kernel
/// and one read of the gradient and stress fewer per stage). Pairs whose kernel gradient is zero
/// (beyond the support, inside the list's Verlet skin) add nothing to any term and are skipped
/// before their source row is read.
template <class ExecSpace, int Dim, class MemorySpace, class Pairs, class StressView, class Boundary = NoBoundary<Dim>,
          class ArtificialStress = NoArtificialStressPairs, class StressRates = NoParticleStressRates>
void compute_standard_sph_rates(const ExecSpace& exec, const NeighbourList<MemorySpace>& list, const Pairs& pairs,
                                const StandardSphSources<Dim, MemorySpace>& sources, const StressView& stress,
                                const MomentumParameters<Dim>& params,
                                const nondeduced_t<TensorField<Dim, MemorySpace>>& cspm_correction,
                                const NodeRates<Dim, MemorySpace>& rates, const Boundary& boundary = Boundary{},
                                const ArtificialStress& artificial_stress = ArtificialStress{},
                                const StressRates& stress_rates = StressRates{}) {
  if (sources.difference_form != params.cspm)
    throw std::invalid_argument(std::string("compute_standard_sph_rates: the sources were packed for the ") +
                                (sources.difference_form ? "CSPM difference" : "symmetric") +
                                " form, the parameters ask for the other");
  if (ArtificialStress::active && !sources.has_artificial_stress)
    throw std::invalid_argument("compute_standard_sph_rates: the artificial stress needs sources packed with R");
  const auto& gradients = pair_gradients(pairs);
  if (!gradients.matches(list))
    throw std::invalid_argument("compute_standard_sph_rates: the pair kernel cache is smaller than the list");
  if (sources.size() != list.num_targets() || rates.acceleration.extent(0) != list.num_targets() ||
      (rates.velocity_gradient.extent(0) > 0 && rates.velocity_gradient.extent(0) != list.num_targets()))
    throw std::invalid_argument("compute_standard_sph_rates: sources, rates and list targets differ in length");
  if (list.num_targets() > 0 && (cspm_correction.extent(0) > 0) != params.cspm)
    throw std::invalid_argument(
        "compute_standard_sph_rates: CSPM needs both the correction matrices and params.cspm (or neither)");
  if (params.cspm)
    detail::standard_sph_rates_loop<true>(exec, list, gradients, sources, stress, params, cspm_correction, rates,
                                          boundary, artificial_stress, stress_rates);
  else
    detail::standard_sph_rates_loop<false>(exec, list, gradients, sources, stress, params, cspm_correction, rates,
                                           boundary, artificial_stress, stress_rates);
}

}  // namespace spsph
