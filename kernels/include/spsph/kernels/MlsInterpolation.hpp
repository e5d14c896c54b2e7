#pragma once
// Node <-> stress-point interpolation by linear moving least squares (the "MLS" method,
// Eqs. (4.127)-(4.137), thesis Section 4.8.3).
//
// For target i the field is fitted locally as f(x) ~ a + b . (x - x_i) by minimising the weighted
// residual, Eq. (4.129),
//
//   R(a, b) = sum_j w_ij (a + b . (x_j - x_i) - f_j)^2,   w_ij = W(r_ij),
//
// over the source neighbours j with W(r_ij) > 0; the weight is the SPH kernel itself, without a
// volume factor (Section 4.8.3, below Eq. (4.129): "the MLS weight function is defined to be the same as the SPH kernel
// function"). The interpolated value is f(x_i) = a. Setting dR/da = dR/db = 0, Eq. (4.130), gives
// the (Dim+1) x (Dim+1) normal equations M [a; b] = r with the moment matrix M = sum_j w p_j p_j^T
// and r = sum_j w p_j f_j, p_j = (1, x_j - x_i); eliminating b from them is exactly the closed form
// printed as Eqs. (4.131)-(4.133) (velocity) and (4.135)-(4.137) (stress). Every component of the
// source field is fitted independently with the same M.
//
// Implementation: the coordinates are centred on the target and scaled by the kernel's support
// radius, p_j = (1, (x_j - x_i) / radius), so every entry of M lies in [-sum w, sum w] and M is well
// conditioned; M is a fixed-size Eigen::Matrix<Real, Dim+1, Dim+1> built and solved inside the
// parallel loop with determinant() and inverse() (Eigen's closed-form cofactor paths for fixed sizes
// up to 4x4, EIGEN_DEVICE_FUNC, so the same code runs on host and CUDA devices). Each target is a
// pure gather over its neighbour list: no atomics, deterministic for any thread count. Linear fields
// are reproduced to round-off wherever M is regular, including at boundaries and corners.
//
// Safeguard. The thesis notes (Section 4.8.3, after Eq. (4.137)) that where the neighbourhood is truncated,
// at material boundaries, the moment tensors can become singular, and adapts them there with
// reflections of the internal particles (Sanchez and Randles, 2012). That reflection procedure is not
// implemented here. Instead, when fewer than Dim + 1 neighbours have w > 0, or when
//
//   |det M| <= mls_relative_det_tolerance * (sum_j w_ij)^(Dim+1)
//
// (det of the scaled M relative to its scale; e.g. sources that are all collinear in 2D or coplanar
// in 3D), the target falls back to the Shepard value sum_j w_ij f_j / sum_j w_ij with the same
// weights (zero when sum w = 0), which is finite and reproduces constants.

#include <spsph/core/Math.hpp>
#include <spsph/core/Types.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/ShepardInterpolation.hpp>

#include <Eigen/Dense>

#include <stdexcept>

namespace spsph {

/// |det M| / (sum w)^(Dim+1) of the scaled moment matrix at or below which mls_interpolate falls
/// back to the Shepard value. With the cubic spline at h = 1.2 dx the node and stress-point lattices
/// of the tests never go below about 2e-2 (1D), 3e-4 (2D) and 3e-6 (3D, at corners); exactly
/// degenerate neighbourhoods give round-off, ~1e-17.
constexpr Real mls_relative_det_tolerance = 1e-10;

/// Fits every component of source_field (one row per source particle) by linear MLS around each
/// target and stores the fitted value at the target. A target with no neighbour gets zero.
template <class ExecSpace, int Dim, class MemorySpace, class Kernel>
void mls_interpolate(const ExecSpace& exec, const NeighbourList<MemorySpace>& list,
                     const VectorField<Dim, MemorySpace>& target_position,
                     const nondeduced_t<VectorField<Dim, MemorySpace>>& source_position,
                     const nondeduced_t<ScalarField<MemorySpace>>& /*source_mass*/,
                     const nondeduced_t<ScalarField<MemorySpace>>& /*source_density*/, const Kernel& kernel,
                     const nondeduced_t<ConstMultiField<MemorySpace>>& source_field,
                     const nondeduced_t<MultiField<MemorySpace>>& target_field) {
  check_interpolation_fields("mls_interpolate", list, target_position, source_field, target_field);
  const int ncomp = static_cast<int>(source_field.extent(1));
  using Moment = Eigen::Matrix<Real, Dim + 1, Dim + 1>;
  const Real inv_radius = 1 / kernel.support_radius();
  const Real tolerance = mls_relative_det_tolerance;
  Kokkos::parallel_for(
      "spsph::mls_interpolate", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()),
      KOKKOS_LAMBDA(const int i) {
        Moment moment = Moment::Zero();
        Real rhs[max_interpolated_components][Dim + 1] = {};
        int count = 0;
        for (int k = list.begin(i); k < list.end(i); ++k) {
          const int j = list.neighbour(k);
          const auto pair = pair_geometry<Dim>(target_position, i, source_position, j);
          const Real w = kernel.value(pair.r);
          if (!(w > 0)) continue;  // outside the domain of influence
          ++count;
          Real p[Dim + 1];
          p[0] = 1;
          for (int d = 0; d < Dim; ++d) p[d + 1] = -pair.xij[d] * inv_radius;  // (x_j - x_i) / radius
          for (int a = 0; a <= Dim; ++a)
            for (int b = 0; b <= Dim; ++b) moment(a, b) += w * p[a] * p[b];
          for (int c = 0; c < ncomp; ++c) {
            const Real wf = w * source_field(j, c);
            for (int a = 0; a <= Dim; ++a) rhs[c][a] += wf * p[a];
          }
        }
        const Real weight_sum = moment(0, 0);
        Real threshold = tolerance;
        for (int a = 0; a <= Dim; ++a) threshold *= weight_sum;
        const Real det = count > Dim ? moment.determinant() : Real(0);
        if (count > Dim && math::abs(det) > threshold) {
          const Moment inverse = moment.inverse();
          for (int c = 0; c < ncomp; ++c) {
            Real value = 0;
            for (int b = 0; b <= Dim; ++b) value += inverse(0, b) * rhs[c][b];
            target_field(i, c) = value;
          }
        } else {  // too few or degenerate neighbours: Shepard value with the same weights
          const Real inv = weight_sum > 0 ? 1 / weight_sum : Real(0);
          for (int c = 0; c < ncomp; ++c) target_field(i, c) = rhs[c][0] * inv;
        }
      });
}

}  // namespace spsph
