#pragma once
// The pair sums of a Standard SPH stage (StandardSphRates.hpp) for 8 (AVX-512) or 4 (AVX2)
// consecutive targets at once, one per SIMD lane (core/LaneSimd.hpp), over a SlicedPairCache
// (SlicedPairCache.hpp): row r of a group holds the r-th pair of each of its 8 targets, so x_ij and
// grad W of a lane's pairs are one vector load each, and the neighbour rows are gathered lane by
// lane. With 4 lanes a group of the cache is two passes. Every lane runs the scalar loop's
// operations in the same order on the same pairs (the cache keeps them in list order), selecting
// its old sums where its target has no pair left, so each target's sums are bitwise the scalar
// loop's: the tests compare them with the scalar loop, and the golden runs hold.
//
// Host builds with AVX-512 or AVX2 only (SPSPH_LANE_SIMD). With the artificial stress (Eq. (4.82))
// the cache must hold W_ij (filled `with_values`): its f_ij = W_ij / W(dx) per pair.

#include <spsph/core/LaneSimd.hpp>

#if SPSPH_LANE_SIMD
#include <spsph/kernels/ArtificialStress.hpp>
#include <spsph/kernels/MomentumRate.hpp>
#include <spsph/kernels/SlicedPairCache.hpp>
#include <spsph/kernels/SlicedPairLanes.hpp>
#include <spsph/kernels/StandardSphSources.hpp>
#include <spsph/kernels/ViscosityLanes.hpp>

#include <stdexcept>

namespace spsph::detail {

/// KernelRatioPower (ArtificialStress.hpp) per lane: the same squarings in the same order, the
/// square root and pow lane by lane (both correctly rounded or the same function: bitwise).
inline simd::Reals kernel_ratio_power(const KernelRatioPower& power, const simd::Reals& f) {
  simd::Reals result;
  if (power.whole < 0) {
    for (int l = 0; l < simd::lanes; ++l) result[l] = math::pow(f[l], power.exponent);
    return result;
  }
  for (int l = 0; l < simd::lanes; ++l) result[l] = power.half ? math::sqrt(f[l]) : Real(1);
  simd::Reals base = f;
  for (int e = power.whole; e > 0; e >>= 1) {
    if (e & 1) result *= base;
    base *= base;
  }
  return result;
}

/// load_packed_stress (StandardSphSources.hpp) for a lane's worth of rows: `column(c)` gives
/// column c of each lane's row.
template <int Dim, class Column>
inline void load_packed_stress_lanes(const Column& column, int first, simd::Reals (&t)[Dim][Dim]) {
  for (int a = 0; a < Dim; ++a)
    for (int b = a; b < Dim; ++b) t[a][b] = t[b][a] = column(first + packed_stress_index<Dim>(a, b));
}

/// For each target i: acc (the stress divergence, Eq. (4.37) or CSPM's difference form, and the
/// artificial viscosity, Eqs. (4.70)-(4.73)) and grad (the velocity gradient, Eq. (4.18), with
/// grad~W under CSPM, Eq. (4.79)) over its pairs, then `finish(i, rho_i, u_i, acc, grad)`.
template <bool Cspm, int Dim, class ExecSpace, class MemorySpace, class ArtificialStress, class Finish>
void standard_sph_pair_sums_lanes(const ExecSpace& exec, const SlicedPairCache<Dim, MemorySpace>& cache,
                                  const StandardSphSources<Dim, MemorySpace>& sources,
                                  const MomentumParameters<Dim>& params,
                                  const TensorField<Dim, MemorySpace>& cspm_correction,
                                  const ArtificialStress& artificial_stress, const Finish& finish) {
  using V = simd::Reals;
  using M = simd::Masks;
  using S = StandardSphSources<Dim, MemorySpace>;
  using Lanes = SlicedPairLanes<Dim, MemorySpace>;
  constexpr int W = Lanes::W;
  const Lanes lanes(cache);
  const Real* const rows = sources.rows.data();
  const int width = static_cast<int>(sources.rows.extent(1));
  if (ArtificialStress::active && cache.w_pair.extent(0) < cache.capacity_rows())
    throw std::invalid_argument(
        "compute_standard_sph_rates: the artificial stress over a sliced pair cache needs its W_ij "
        "(update_sliced_pair_cache with_values)");
  const ViscosityLanes viscosity(params);
  Kokkos::parallel_for(
      "spsph::standard_sph_rates_lanes", Kokkos::RangePolicy<ExecSpace>(exec, 0, lanes.passes()), [=](const int p) {
        const V zero = {};
        const typename Lanes::Pass pass = lanes.pass(p);
        const int(&target)[W] = pass.target;  // lanes past the last target read it, never finish it
        auto of_targets = [&](int column) {
          V v;
          for (int l = 0; l < W; ++l) v[l] = rows[target[l] * width + column];
          return v;
        };
        V ti[Dim][Dim], ci[Dim][Dim], ui[Dim];
        load_packed_stress_lanes<Dim>(of_targets, S::stress, ti);
        const V rho_i = of_targets(S::density), inv_rho_i = 1 / rho_i;
        for (int d = 0; d < Dim; ++d) ui[d] = of_targets(S::velocity + d);
        for (int a = 0; a < Dim; ++a)
          for (int b = 0; b < Dim; ++b)
            for (int l = 0; l < W; ++l) ci[a][b][l] = Cspm ? cspm_correction(target[l], a, b) : Real(a == b);
        V ri[Dim][Dim];  // R_i (Eqs. (4.84)-(4.90)), when the artificial stress is on
        M ri_zero = M{} - 1;
        if constexpr (ArtificialStress::active) {
          load_packed_stress_lanes<Dim>(of_targets, S::artificial_stress, ri);
          for (int a = 0; a < Dim; ++a)
            for (int b = 0; b < Dim; ++b) ri_zero = ri_zero & (ri[a][b] == zero);
        }
        V acc[Dim], grad[Dim][Dim];
        for (int a = 0; a < Dim; ++a) {
          acc[a] = zero;
          for (int b = 0; b < Dim; ++b) grad[a][b] = zero;
        }
        for (int r = 0; r < pass.rows; ++r) {
          V dw[Dim], x[Dim];
          lanes.load_row(pass, r, x, dw);
          int j[W];
          lanes.load_neighbours(pass, r, j);
          const Real* source[W];
          for (int l = 0; l < W; ++l) source[l] = rows + j[l] * width;
          auto of_sources = [&](int column) {
            V v;
            for (int l = 0; l < W; ++l) v[l] = source[l][column];
            return v;
          };
          V r2 = zero;
          for (int d = 0; d < Dim; ++d) r2 += x[d] * x[d];
          V uij[Dim], dwc[Dim];
          for (int d = 0; d < Dim; ++d) uij[d] = ui[d] - of_sources(S::velocity + d);
          for (int b = 0; b < Dim; ++b) {  // Eq. (4.79): grad~W = grad W . L_i
            dwc[b] = Cspm ? zero : dw[b];
            if (Cspm)
              for (int c = 0; c < Dim; ++c) dwc[b] += dw[c] * ci[c][b];
          }
          const V m_j = of_sources(S::mass), v_j = of_sources(S::volume);
          V grad_new[Dim][Dim], acc_new[Dim];
          for (int a = 0; a < Dim; ++a) {  // Eq. (4.18), as accumulate_velocity_gradient_pair
            const V du = v_j * -uij[a];
            for (int b = 0; b < Dim; ++b) grad_new[a][b] = grad[a][b] + du * dwc[b];
          }
          V tj[Dim][Dim];
          load_packed_stress_lanes<Dim>(of_sources, S::stress, tj);
          for (int a = 0; a < Dim; ++a) {
            acc_new[a] = acc[a];
            if (Cspm) {  // CSPM's difference form of the stress divergence
              const V factor = v_j * inv_rho_i;
              for (int b = 0; b < Dim; ++b) acc_new[a] += factor * (tj[a][b] - ti[a][b]) * dwc[b];
            } else {  // Eq. (4.37) with t = sigma / rho^2
              for (int b = 0; b < Dim; ++b) acc_new[a] += m_j * (ti[a][b] + tj[a][b]) * dw[b];
            }
          }
          {  // the artificial viscosity (Eqs. (4.70)-(4.73))
            V u_dot_x = zero;
            for (int d = 0; d < Dim; ++d) u_dot_x += uij[d] * x[d];
            const V pi = viscosity(u_dot_x, r2, rho_i, of_sources(S::density));
            for (int a = 0; a < Dim; ++a) acc_new[a] -= m_j * pi * dw[a];
          }
          const M has_pair = pass.has_pair(r);
          if constexpr (ArtificialStress::active) {  // Eq. (4.82), as ArtificialStressPairs::accumulate
            V rsum[Dim][Dim];
            M zero_r = ri_zero;
            for (int a = 0; a < Dim; ++a)
              for (int b = 0; b < Dim; ++b) {
                const V rj = of_sources(S::artificial_stress + packed_stress_index<Dim>(a, b));
                rsum[a][b] = ri[a][b] + rj;
                zero_r = zero_r & (rj == zero);
              }
            const V f = lanes.load_values(pass, r) * artificial_stress.inv_w_ref;
            const M tensile = has_pair & ~zero_r & (f > zero);  // skipped when both R vanish or f = 0
            bool any = false;
            for (int l = 0; l < W; ++l) any = any || tensile[l] != 0;
            if (any) {
              const V factor = m_j * kernel_ratio_power(artificial_stress.power, f);
              for (int a = 0; a < Dim; ++a) {
                V with_r = acc_new[a];
                for (int b = 0; b < Dim; ++b) with_r += factor * rsum[a][b] * dw[b];
                acc_new[a] = tensile ? with_r : acc_new[a];
              }
            }
          }
          for (int a = 0; a < Dim; ++a) {
            acc[a] = has_pair ? acc_new[a] : acc[a];
            for (int b = 0; b < Dim; ++b) grad[a][b] = has_pair ? grad_new[a][b] : grad[a][b];
          }
        }
        for (int l = 0; l < pass.lanes_in_use; ++l) {
          Real acc_l[Dim], grad_l[Dim][Dim];
          Vec<Dim> ui_l;
          for (int a = 0; a < Dim; ++a) {
            acc_l[a] = acc[a][l];
            ui_l[a] = ui[a][l];
            for (int b = 0; b < Dim; ++b) grad_l[a][b] = grad[a][b][l];
          }
          finish(pass.first + l, rho_i[l], ui_l, acc_l, grad_l);
        }
      });
}

}  // namespace spsph::detail
#endif
