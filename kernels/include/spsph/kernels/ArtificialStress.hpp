#pragma once
// The artificial stress term of Eq. (4.82) (Monaghan 2000; Gray, Monaghan and Swift 2001) for
// Standard SPH:
//
//   du_i/dt += sum_j m_j f_ij^n (R_i + R_j) . grad_i W_ij,   f_ij = W(r_ij) / W(dx)   (Eq. (4.83))
//
// with R the artificial stress tensor of core/ArtificialStress.hpp and dx the initial particle
// spacing. R < 0 in tension, so the term pushes close pairs under tension apart. The pair term is
// antisymmetric in i, j (grad_j W_ji = -grad_i W_ij), so total momentum is conserved.
//
// The pair term is ArtificialStressPairs, summed by the Standard SPH stage loop itself
// (StandardSphRates.hpp, R packed with the other source data) and by two standalone loops kept for
// other callers and the tests: compute_artificial_stress (per node, from the stage stress) and
// add_artificial_stress_acceleration (a gather over each node's neighbours, adding to an
// acceleration already holding the other terms; no atomics, so deterministic).

#include <spsph/core/ArtificialStress.hpp>
#include <spsph/core/Math.hpp>
#include <spsph/core/StressLayout.hpp>
#include <spsph/core/Types.hpp>
#include <spsph/kernels/MomentumRate.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/PairKernelCache.hpp>
#include <spsph/kernels/ShepardInterpolation.hpp>

#include <cstddef>
#include <stdexcept>
#include <string>

namespace spsph {

/// R per node: LayoutRight, so that a pair gathers its neighbour's four components from one cache
/// line (the default layout put them in four; the gather was most of the acceleration loop's time).
template <int Dim, class MemorySpace>
using ArtificialStressField = Kokkos::View<Real* [Dim][Dim], Kokkos::LayoutRight, MemorySpace>;

/// R(i) = the artificial stress tensor of node i (Eqs. (4.84)-(4.90)) from its stress (a
/// StressLayout<Dim> component field, e.g. ComponentField<StressLayout<Dim>::count, MemorySpace>)
/// and density. Dim = 1 or 2.
template <class ExecSpace, int Dim, class MemorySpace, class StressView>
void compute_artificial_stress(const ExecSpace& exec, const StressView& stress,
                               const nondeduced_t<ScalarField<MemorySpace>>& density, Real epsilon,
                               const ArtificialStressField<Dim, MemorySpace>& R) {
  static_assert(Dim >= 1 && Dim <= 2,
                "compute_artificial_stress: only 1D and 2D are supported; 3D needs an eigen-decomposition");
  if (stress.extent(1) != static_cast<std::size_t>(StressLayout<Dim>::count))
    throw std::invalid_argument("compute_artificial_stress: stress has " + std::to_string(stress.extent(1)) +
                                " components, expected " + std::to_string(StressLayout<Dim>::count));
  if (stress.extent(0) != R.extent(0) || density.extent(0) != R.extent(0))
    throw std::invalid_argument("compute_artificial_stress: stress, density and R must have the same length");
  Kokkos::parallel_for(
      "spsph::artificial_stress", Kokkos::RangePolicy<ExecSpace>(exec, 0, R.extent(0)), KOKKOS_LAMBDA(const int i) {
        Real s[Dim][Dim], r[Dim][Dim];
        load_stress_matrix<Dim>(stress, i, s);
        artificial_stress<Dim>(s, density(i), epsilon, r);
        for (int a = 0; a < Dim; ++a)
          for (int b = 0; b < Dim; ++b) R(i, a, b) = r[a][b];
      });
}

/// f^n for f in (0, 1]: by repeated squaring when n is a whole or half-whole number (the thesis's
/// 2.5, Gray et al.'s 4: f^2 sqrt(f), f^4), else pow. Within a few ulp of pow and several times
/// faster (pow per tensile pair and stage dominated the artificial-stress term's cost).
struct KernelRatioPower {
  Real exponent = 1;
  int whole = 1;      // floor(n) when n is a multiple of 1/2 below 64, else -1 (use pow)
  bool half = false;  // n - floor(n) = 1/2
  explicit KernelRatioPower(Real n) : exponent(n) {
    const Real twice = 2 * n;
    if (twice == static_cast<Real>(static_cast<int>(twice)) && n < 64) {
      whole = static_cast<int>(twice) / 2;
      half = static_cast<int>(twice) % 2 == 1;
    } else {
      whole = -1;
    }
  }
  KOKKOS_INLINE_FUNCTION Real operator()(Real f) const {
    if (whole < 0) return math::pow(f, exponent);
    Real result = half ? math::sqrt(f) : Real(1), base = f;
    for (int e = whole; e > 0; e >>= 1) {
      if (e & 1) result *= base;
      base *= base;
    }
    return result;
  }
};

/// The pair term of Eq. (4.82) for the fused Standard SPH stage loop (StandardSphRates.hpp):
/// acc += m_j f_ij^n (R_i + R_j) . grad_i W_ij, f_ij = W(r_ij) / W(dx), skipped when both R vanish
/// (both in compression) or beyond the support (f = 0). make_artificial_stress_pairs checks n and dx.
template <int Dim, class Kernel>
struct ArtificialStressPairs {
  static constexpr bool active = true;
  Kernel kernel;
  Real inv_w_ref = 0;
  KernelRatioPower power{1};

  KOKKOS_INLINE_FUNCTION void accumulate(Real r2, const Real (&rsum)[Dim][Dim], Real mass_j, const Vec<Dim>& dw,
                                         Real (&acc)[Dim]) const {
    const Real f = kernel.value(math::sqrt(r2)) * inv_w_ref;
    if (!(f > 0)) return;
    const Real factor = mass_j * power(f);
    for (int a = 0; a < Dim; ++a)
      for (int b = 0; b < Dim; ++b) acc[a] += factor * rsum[a][b] * dw[b];
  }
};

/// No artificial stress (the stage loop's default): compiled out.
struct NoArtificialStressPairs {
  static constexpr bool active = false;
};

/// Host: the pair term for kernel `kernel`, exponent n and reference distance dx (the initial spacing).
template <int Dim, class Kernel>
ArtificialStressPairs<Dim, Kernel> make_artificial_stress_pairs(const Kernel& kernel, Real exponent,
                                                                Real reference_distance) {
  if (!(exponent > 0))
    throw std::invalid_argument("artificial stress: exponent n must be > 0 (got " + std::to_string(exponent) + ")");
  const Real w_ref = kernel.value(reference_distance);
  if (!(reference_distance > 0) || !(w_ref > 0))
    throw std::invalid_argument("artificial stress: reference distance " + std::to_string(reference_distance) +
                                " must be > 0 and inside the kernel support (W(dx) > 0)");
  ArtificialStressPairs<Dim, Kernel> pairs;
  pairs.kernel = kernel;
  pairs.inv_w_ref = 1 / w_ref;
  pairs.power = KernelRatioPower(exponent);
  return pairs;
}

/// acceleration(i) += sum_{j != i} m_j f_ij^n (R_i + R_j) . grad_i W_ij over the neighbours j of
/// each target i in `list` (a node -> node list), with x_ij and grad_i W_ij from `pairs` (filled for
/// `list`), f_ij = W(r_ij) / W(reference_distance) and n = `exponent` (2.5 in the thesis). Pairs
/// with both R zero (both in compression) are skipped before the kernel value and the power; pairs
/// outside the kernel support (a Verlet skin) have f = 0 and add nothing. The power is taken per
/// tensile pair and stage rather than cached per step: a cache filled for every pair cost more than
/// it saved wherever few pairs are in tension (colliding rings in free flight: all of them).
template <class ExecSpace, int Dim, class MemorySpace, class Kernel>
void add_artificial_stress_acceleration(const ExecSpace& exec, const NeighbourList<MemorySpace>& list,
                                        const PairKernelCache<Dim, MemorySpace>& pairs, const Kernel& kernel,
                                        const nondeduced_t<ScalarField<MemorySpace>>& mass,
                                        const nondeduced_t<ArtificialStressField<Dim, MemorySpace>>& R, Real exponent,
                                        Real reference_distance,
                                        const nondeduced_t<VectorField<Dim, MemorySpace>>& acceleration) {
  const auto term = make_artificial_stress_pairs<Dim>(kernel, exponent, reference_distance);
  if (list.num_targets() != acceleration.extent(0) || list.num_targets() != R.extent(0))
    throw std::invalid_argument(
        "add_artificial_stress_acceleration: list targets, R and acceleration differ in length");
  if (pairs.size() < list.num_pairs())
    throw std::invalid_argument("add_artificial_stress_acceleration: the pair cache is smaller than the list");
  const auto xij = pairs.xij;
  const auto grad_w = pairs.grad_w;
  Kokkos::parallel_for(
      "spsph::artificial_stress_acceleration", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()),
      KOKKOS_LAMBDA(const int i) {
        Real ri[Dim][Dim];
        bool ri_zero = true;
        for (int a = 0; a < Dim; ++a)
          for (int b = 0; b < Dim; ++b) {
            ri[a][b] = R(i, a, b);
            ri_zero = ri_zero && ri[a][b] == 0;
          }
        Real acc[Dim] = {};
        for (int k = list.begin(i); k < list.end(i); ++k) {
          const int j = list.neighbour(k);
          if (j == i) continue;
          Real rsum[Dim][Dim];
          bool zero = ri_zero;
          for (int a = 0; a < Dim; ++a)
            for (int b = 0; b < Dim; ++b) {
              const Real rj = R(j, a, b);
              rsum[a][b] = ri[a][b] + rj;
              zero = zero && rj == 0;
            }
          if (zero) continue;  // both in compression: skip the kernel evaluation and the power
          Real r2 = 0;
          Vec<Dim> dw;
          for (int d = 0; d < Dim; ++d) {
            r2 += xij(k, d) * xij(k, d);
            dw[d] = grad_w(k, d);
          }
          term.accumulate(r2, rsum, mass(j), dw, acc);
        }
        for (int a = 0; a < Dim; ++a) acceleration(i, a) += acc[a];
      });
}

}  // namespace spsph
