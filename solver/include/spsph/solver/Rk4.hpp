#pragma once
// The classic fourth-order Runge-Kutta scheme of Eqs. (4.98)-(4.100), (4.107)-(4.112), as field
// updates: stage states phi_s = phi^t + a_s dt k_{s-1} with a = (1/2, 1/2, 1) and the final
// phi^{t+dt} = phi^t + dt/6 (k1 + 2 k2 + 2 k3 + k4).

#include <spsph/core/Types.hpp>

namespace spsph::rk4 {

/// Stage-time fractions c_s and weights b_s of the classic scheme.
constexpr Real stage_time[4] = {0, 0.5, 0.5, 1};
constexpr Real weight[4] = {1.0 / 6, 2.0 / 6, 2.0 / 6, 1.0 / 6};

/// acc += weight * dt * k; and, unless `last`, stage = base + next_fraction * dt * k.
/// On the last stage, base becomes base + acc (the new state). Works on rank-1 and rank-2 Views.
template <class ExecSpace, class View>
void accumulate_stage(const ExecSpace& exec, const View& base, const View& k, const View& acc, const View& stage,
                      Real stage_weight_dt, Real next_fraction_dt, bool first, bool last) {
  const std::size_t n = base.extent(0);
  if constexpr (static_cast<int>(View::rank) == 1) {
    Kokkos::parallel_for(
        "spsph::rk4_stage", Kokkos::RangePolicy<ExecSpace>(exec, 0, n), KOKKOS_LAMBDA(const std::size_t i) {
          const Real a = (first ? Real(0) : acc(i)) + stage_weight_dt * k(i);
          if (last) {
            base(i) += a;
            stage(i) = base(i);
          } else {
            acc(i) = a;
            stage(i) = base(i) + next_fraction_dt * k(i);
          }
        });
  } else {
    const int nc = static_cast<int>(base.extent(1));
    Kokkos::parallel_for(
        "spsph::rk4_stage", Kokkos::RangePolicy<ExecSpace>(exec, 0, n), KOKKOS_LAMBDA(const std::size_t i) {
          for (int c = 0; c < nc; ++c) {
            const Real a = (first ? Real(0) : acc(i, c)) + stage_weight_dt * k(i, c);
            if (last) {
              base(i, c) += a;
              stage(i, c) = base(i, c);
            } else {
              acc(i, c) = a;
              stage(i, c) = base(i, c) + next_fraction_dt * k(i, c);
            }
          }
        });
  }
}

}  // namespace spsph::rk4
