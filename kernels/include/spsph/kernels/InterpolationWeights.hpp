#pragma once
// Interpolation weights of a fixed neighbour list. Every node <-> stress-point transfer of
// Stress-Particle SPH is linear in the source values,
//
//   f(x_i) = sum_k phi_k f_{j(k)}     over the pairs k of target i,
//
// with weights phi that depend on the geometry only: Average (1 / N over the neighbours with
// W > 0, Eqs. (4.123)-(4.124)), SPH-CSPM / Shepard (V_j W_ij / sum V W, Eqs. (4.125)-(4.126)),
// linear MLS (w_j p_0^T M^-1 p_j, the shape functions of Eqs. (4.127)-(4.137), with the Shepard
// fallback of MlsInterpolation.hpp), and the owner average of Dyka's 1D scheme. Positions change only
// between steps, so a phase computes phi once per step (once at all with fixed positions) and every
// RK4 stage only streams it (apply_interpolation_weights, or fused into the stage loops of
// StressParticleStage.hpp). Tests check phi against the direct
// kernels (TestInterpolationWeights).

#include <spsph/core/Types.hpp>
#include <spsph/kernels/InterpolationMethod.hpp>
#include <spsph/kernels/MlsInterpolation.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/ShepardInterpolation.hpp>

#include <Eigen/Dense>

#include <stdexcept>

namespace spsph {

/// phi for every pair of `list`, in list order.
template <class MemorySpace>
using InterpolationWeights = Kokkos::View<Real*, MemorySpace>;

namespace detail {

template <class ExecSpace, int Dim, class MemorySpace, class Kernel>
void compute_mls_weights(const ExecSpace& exec, const NeighbourList<MemorySpace>& list,
                         const VectorField<Dim, MemorySpace>& target_position,
                         const VectorField<Dim, MemorySpace>& source_position, const Kernel& kernel,
                         const InterpolationWeights<MemorySpace>& phi) {
  using Moment = Eigen::Matrix<Real, Dim + 1, Dim + 1>;
  const Real inv_radius = 1 / kernel.support_radius();
  const Real tolerance = mls_relative_det_tolerance;
  Kokkos::parallel_for(
      "spsph::mls_weights", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()), KOKKOS_LAMBDA(const int i) {
        Moment moment = Moment::Zero();
        int count = 0;
        for (int k = list.begin(i); k < list.end(i); ++k) {
          const auto pair = pair_geometry<Dim>(target_position, i, source_position, list.neighbour(k));
          const Real w = kernel.value(pair.r);
          if (!(w > 0)) continue;
          ++count;
          Real p[Dim + 1];
          p[0] = 1;
          for (int d = 0; d < Dim; ++d) p[d + 1] = -pair.xij[d] * inv_radius;
          for (int a = 0; a <= Dim; ++a)
            for (int b = 0; b <= Dim; ++b) moment(a, b) += w * p[a] * p[b];
        }
        const Real weight_sum = moment(0, 0);
        Real threshold = tolerance;
        for (int a = 0; a <= Dim; ++a) threshold *= weight_sum;
        const bool regular = count > Dim && math::abs(moment.determinant()) > threshold;
        Real row[Dim + 1] = {};
        if (regular) {
          const Moment inverse = moment.inverse();
          for (int b = 0; b <= Dim; ++b) row[b] = inverse(0, b);
        } else {
          row[0] = weight_sum > 0 ? 1 / weight_sum : Real(0);  // Shepard fallback
        }
        for (int k = list.begin(i); k < list.end(i); ++k) {
          const auto pair = pair_geometry<Dim>(target_position, i, source_position, list.neighbour(k));
          const Real w = kernel.value(pair.r);
          Real value = row[0];
          if (regular)
            for (int d = 0; d < Dim; ++d) value += row[d + 1] * (-pair.xij[d] * inv_radius);
          phi(k) = w > 0 ? w * value : Real(0);
        }
      });
}

}  // namespace detail

/// Unnormalised weight of one pair: V_j W_ij (Shepard, Eq. (4.126)) or 1 where W_ij > 0 (Average,
/// Eq. (4.124)). Shared by compute_interpolation_weights and the fused refresh_transfer_pairs.
KOKKOS_INLINE_FUNCTION Real unnormalised_weight(bool shepard, Real source_mass, Real source_density, Real w) {
  return shepard ? source_mass / source_density * w : Real(w > 0 ? 1 : 0);
}

/// Divides target i's weights by their sum (all zero when the sum is).
template <class MemorySpace>
KOKKOS_INLINE_FUNCTION void normalise_weights(const NeighbourList<MemorySpace>& list,
                                              const InterpolationWeights<MemorySpace>& phi, int i, Real sum) {
  const Real inv = sum > 0 ? 1 / sum : Real(0);
  for (int k = list.begin(i); k < list.end(i); ++k) phi(k) *= inv;
}

/// (Re)allocates `phi` when it cannot hold the list's pairs (moving particles reuse the storage).
template <class MemorySpace>
void reserve_weights(InterpolationWeights<MemorySpace>& phi, std::size_t pairs) {
  if (phi.extent(0) < pairs)
    phi = InterpolationWeights<MemorySpace>(
        Kokkos::view_alloc("spsph::interpolation_weights", Kokkos::WithoutInitializing), pairs);
}

/// Weights of `method` for `list` (targets at target_position, sources at source_position), into
/// `phi` (reallocated only when too small).
template <class ExecSpace, int Dim, class MemorySpace, class Kernel>
void compute_interpolation_weights(const ExecSpace& exec, InterpolationMethod method,
                                   const NeighbourList<MemorySpace>& list,
                                   const VectorField<Dim, MemorySpace>& target_position,
                                   const nondeduced_t<VectorField<Dim, MemorySpace>>& source_position,
                                   const nondeduced_t<ScalarField<MemorySpace>>& source_mass,
                                   const nondeduced_t<ScalarField<MemorySpace>>& source_density, const Kernel& kernel,
                                   InterpolationWeights<MemorySpace>& phi_out) {
  reserve_weights(phi_out, list.num_pairs());
  const auto phi = phi_out;
  if (method == InterpolationMethod::Mls) {
    detail::compute_mls_weights(exec, list, target_position, source_position, kernel, phi);
    return;
  }
  const bool shepard = method == InterpolationMethod::Shepard;
  Kokkos::parallel_for(
      "spsph::interpolation_weights", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()),
      KOKKOS_LAMBDA(const int i) {
        Real sum = 0;
        for (int k = list.begin(i); k < list.end(i); ++k) {
          const int j = list.neighbour(k);
          const Real w = kernel.value(pair_geometry<Dim>(target_position, i, source_position, j).r);
          phi(k) = unnormalised_weight(shepard, source_mass(j), source_density(j), w);
          sum += phi(k);
        }
        normalise_weights(list, phi, i, sum);
      });
}

template <class ExecSpace, int Dim, class MemorySpace, class Kernel>
InterpolationWeights<MemorySpace> compute_interpolation_weights(
    const ExecSpace& exec, InterpolationMethod method, const NeighbourList<MemorySpace>& list,
    const VectorField<Dim, MemorySpace>& target_position,
    const nondeduced_t<VectorField<Dim, MemorySpace>>& source_position,
    const nondeduced_t<ScalarField<MemorySpace>>& source_mass,
    const nondeduced_t<ScalarField<MemorySpace>>& source_density, const Kernel& kernel) {
  InterpolationWeights<MemorySpace> phi;
  compute_interpolation_weights(exec, method, list, target_position, source_position, source_mass, source_density,
                                kernel, phi);
  return phi;
}

/// Owner-average weights (Dyka 1995, Section 5.2). Stress-point targets (`targets_are_nodes` false):
/// phi = 1 on the pair with the owner node, so u_j = u_owner. Node targets: phi = 1 / (owned
/// stress-points in the list) on the pairs with the node's own stress-points, so sigma_i = their
/// mean. The owner lies within the support (r = l dx < 2h), so it is always in the list.
template <class ExecSpace, class MemorySpace>
void compute_owner_weights(const ExecSpace& exec, const NeighbourList<MemorySpace>& list,
                           const IndexField<MemorySpace>& owner, bool targets_are_nodes,
                           InterpolationWeights<MemorySpace>& phi_out) {
  reserve_weights(phi_out, list.num_pairs());
  const auto phi = phi_out;
  Kokkos::parallel_for(
      "spsph::owner_weights", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()), KOKKOS_LAMBDA(const int i) {
        int owned = 0;
        for (int k = list.begin(i); k < list.end(i); ++k) {
          const int j = list.neighbour(k);
          const bool mine = targets_are_nodes ? owner(j) == i : owner(i) == j;
          phi(k) = mine ? 1 : 0;
          owned += mine ? 1 : 0;
        }
        const Real inv = owned > 0 ? Real(1) / owned : Real(0);
        for (int k = list.begin(i); k < list.end(i); ++k) phi(k) *= inv;
      });
}

template <class ExecSpace, class MemorySpace>
InterpolationWeights<MemorySpace> compute_owner_weights(const ExecSpace& exec, const NeighbourList<MemorySpace>& list,
                                                        const IndexField<MemorySpace>& owner, bool targets_are_nodes) {
  InterpolationWeights<MemorySpace> phi;
  compute_owner_weights(exec, list, owner, targets_are_nodes, phi);
  return phi;
}

/// target(i, c) = sum_k phi_k source(j(k), c).
template <class ExecSpace, class MemorySpace>
void apply_interpolation_weights(const ExecSpace& exec, const NeighbourList<MemorySpace>& list,
                                 const InterpolationWeights<MemorySpace>& phi,
                                 const nondeduced_t<ConstMultiField<MemorySpace>>& source_field,
                                 const nondeduced_t<MultiField<MemorySpace>>& target_field) {
  const int ncomp = static_cast<int>(source_field.extent(1));
  if (ncomp > max_interpolated_components || static_cast<int>(target_field.extent(1)) != ncomp)
    throw std::invalid_argument("apply_interpolation_weights: component counts differ or exceed the maximum");
  if (target_field.extent(0) != list.num_targets() || phi.extent(0) < list.num_pairs())
    throw std::invalid_argument("apply_interpolation_weights: sizes do not match the neighbour list");
  Kokkos::parallel_for(
      "spsph::apply_interpolation_weights", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()),
      KOKKOS_LAMBDA(const int i) {
        Real sum[max_interpolated_components] = {};
        for (int k = list.begin(i); k < list.end(i); ++k)
          for (int c = 0; c < ncomp; ++c) sum[c] += phi(k) * source_field(list.neighbour(k), c);
        for (int c = 0; c < ncomp; ++c) target_field(i, c) = sum[c];
      });
}

}  // namespace spsph
