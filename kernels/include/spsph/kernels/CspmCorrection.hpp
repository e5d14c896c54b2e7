#pragma once
// Corrective SPH (CSPM) gradient correction, Eqs. (4.79)-(4.81).
//
// The raw difference-form gradient g_c = sum_j V_j (f_j - f_i) dW_ij/dx_c approximates
// sum_a (df/dx_a) A_ac with A_ac = sum_j V_j (x_j - x_i)_a dW_ij/dx_c (Eq. (4.81)), so
// grad f = A^-T g, i.e. (grad f)_b = sum_c g_c (A^-1)_cb. The thesis prints (4.79)-(4.80) as A^-1 g.
// With a radial kernel, dW_ij = x_ij W'(r) / r, A_ac = -sum_j V_j x_a x_c W' / r is symmetric for any
// particle arrangement, so the two are the same here (a mutant that transposes M changes nothing);
// the transposed form is the one that stays exact for a linear field should the gradient not be
// radial. The kernel stores M = A^-1 per target; corrected kernel gradients are dW~_b = sum_c dW_c M_cb.

#include <spsph/core/SmallMatrix.hpp>
#include <spsph/core/Types.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/ShepardInterpolation.hpp>

namespace spsph {

template <class ExecSpace, int Dim, class MemorySpace, class Kernel>
void compute_cspm_correction(const ExecSpace& exec, const NeighbourList<MemorySpace>& list,
                             const VectorField<Dim, MemorySpace>& target_position,
                             const nondeduced_t<VectorField<Dim, MemorySpace>>& source_position,
                             const nondeduced_t<ScalarField<MemorySpace>>& source_mass,
                             const nondeduced_t<ScalarField<MemorySpace>>& source_density, const Kernel& kernel,
                             const nondeduced_t<TensorField<Dim, MemorySpace>>& inverse_correction) {
  Kokkos::parallel_for(
      "spsph::cspm_correction", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()),
      KOKKOS_LAMBDA(const int i) {
        Real a[Dim][Dim] = {};
        for (int k = list.begin(i); k < list.end(i); ++k) {
          const int j = list.neighbour(k);
          const auto pair = pair_geometry<Dim>(target_position, i, source_position, j);
          const auto dw = kernel.gradient(pair.xij, pair.r);
          const Real volume = source_mass(j) / source_density(j);
          for (int r = 0; r < Dim; ++r)
            for (int c = 0; c < Dim; ++c) a[r][c] -= volume * pair.xij[r] * dw[c];  // x_j - x_i = -x_ij
        }
        invert_small_matrix<Dim>(a);
        for (int r = 0; r < Dim; ++r)
          for (int c = 0; c < Dim; ++c) inverse_correction(i, r, c) = a[r][c];
      });
}

/// Whether a correction M = A^-1 amplifies gradients by at most `max_gain` (its largest absolute
/// row sum). A full support gives M = I (gain 1), a flat free surface about 2 in its normal
/// direction; a node with only a few neighbours gives an A near singular and gains of 10 and more,
/// which turn the noise of its few neighbours into forces.
template <int Dim, class Correction>
KOKKOS_INLINE_FUNCTION bool correction_within_gain(const Correction& correction, int i, Real max_gain) {
  for (int r = 0; r < Dim; ++r) {
    Real row = 0;
    for (int c = 0; c < Dim; ++c) row += math::abs(correction(i, r, c));
    if (!(row <= max_gain)) return false;
  }
  return true;
}

/// Replaces every correction whose gain exceeds `max_gain` by the identity (the plain SPH
/// gradient): the correction is meant for truncated supports, not for nearly isolated nodes.
template <class ExecSpace, int Dim, class MemorySpace>
void limit_cspm_correction(const ExecSpace& exec, const TensorField<Dim, MemorySpace>& correction, Real max_gain) {
  Kokkos::parallel_for(
      "spsph::limit_cspm_correction", Kokkos::RangePolicy<ExecSpace>(exec, 0, correction.extent(0)),
      KOKKOS_LAMBDA(const int i) {
        if (correction_within_gain<Dim>(correction, i, max_gain)) return;
        for (int r = 0; r < Dim; ++r)
          for (int c = 0; c < Dim; ++c) correction(i, r, c) = r == c ? 1 : 0;
      });
}

/// Corrected kernel gradient dW~_b = sum_c dW_c M_cb for target i (identity when `correction` is
/// empty).
template <int Dim, class Correction>
KOKKOS_INLINE_FUNCTION Vec<Dim> corrected_gradient(const Vec<Dim>& dw, const Correction& correction, int i) {
  if (correction.extent(0) == 0) return dw;
  Vec<Dim> g;
  for (int b = 0; b < Dim; ++b) {
    g[b] = 0;
    for (int c = 0; c < Dim; ++c) g[b] += dw[c] * correction(i, c, b);
  }
  return g;
}

}  // namespace spsph
