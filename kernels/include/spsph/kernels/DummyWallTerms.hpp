#pragma once
// Rigid no-slip walls made of dummy nodes (Section 4.4): the pair terms between material
// particles (targets) and the dummy nodes behind a wall.
//
// A dummy node B takes its velocity and stress from the interior particle A it interacts with
// (pairwise, so each pair sees its own mirror):
//   u_B = (1 - beta) u_A + beta u_wall,  beta = min(beta_max, 1 + d_B / d_A)     Eqs. (4.61)-(4.63)
//   sigma_B = sigma_A                                                           Eq. (4.64)
// On a free-slip wall (wall.slip, not in the thesis) only the normal velocity is mirrored,
// u_B = u_A - beta (u_A . n) n, and the stress is mirrored, sigma_B = R sigma_A R, R = I - 2 n n.
// with d_A, d_B the distances of A and B to the wall and u_wall = 0 (walls are fixed). beta_max
// caps the extrapolation for particles close to the wall; the thesis quotes 1.5-2 from the
// literature, 1.5 is the default here.
//
// Standard SPH: the dummies enter the node momentum (4.37) with AV and the node velocity gradient.
// Stress-Particle SPH (Section 4.8.6): they enter the node momentum (4.152) with the node's
// interpolated stress as sigma_A, and the stress-point velocity gradient (4.153) with the
// stress-point's interpolated velocity as u_A, which is where the no-slip condition acts.
// Gathers over each target's dummy pairs, like every other pair loop: deterministic.

#include <spsph/core/DummyNodeSet.hpp>
#include <spsph/core/Math.hpp>
#include <spsph/core/WallGeometry.hpp>
#include <spsph/kernels/CellGrid.hpp>
#include <spsph/kernels/MomentumRate.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/PairKernelCache.hpp>

namespace spsph {

template <int Dim, class MemorySpace>
struct DummyWallPairs;

template <int Dim, class MemorySpace>
KOKKOS_INLINE_FUNCTION void accumulate_dummy_wall_pairs(const DummyWallPairs<Dim, MemorySpace>& walls,
                                                        const MomentumParameters<Dim>& params, int i,
                                                        const Real (&si)[Dim][Dim], Real rho_i, const Vec<Dim>& u_i,
                                                        Real (&acc)[Dim], Real (&grad)[Dim][Dim]);
template <int Dim, class MemorySpace>
KOKKOS_INLINE_FUNCTION void accumulate_dummy_velocity_gradient(const DummyWallPairs<Dim, MemorySpace>& walls, int j,
                                                               const Real (&u_j)[Dim], Real (&grad)[Dim][Dim]);

/// Dummy pairs of one target set (nodes or stress-points), refreshed once per step; the boundary
/// policy (BoundaryPolicy.hpp) of the rigid no-slip walls.
template <int Dim, class MemorySpace>
struct DummyWallPairs {
  bool active = false;                            // false: no walls; the loops skip all of this
  NeighbourList<MemorySpace> list;                // target -> dummy nodes
  PairKernelCache<Dim, MemorySpace> pairs;        // x_iB, grad_i W_iB of `list`
  ScalarField<MemorySpace> target_wall_distance;  // d_A of every target
  ScalarField<MemorySpace> dummy_mass, dummy_density, dummy_wall_distance;
  VectorField<Dim, MemorySpace> dummy_normal;  // unit, towards the material
  ScalarField<MemorySpace> dummy_slip;         // 1: free-slip wall, 0: no-slip
  Real beta_max = 1.5;

  /// u_A - u_B for target velocity u with dummy b and beta = 1 - keep: beta u (no-slip), or
  /// beta (u . n) n (free slip, only the normal component mirrored).
  KOKKOS_INLINE_FUNCTION void relative_velocity(int b, Real keep, const Real* u, Real (&out)[Dim]) const {
    if (!free_slip(b)) {
      for (int d = 0; d < Dim; ++d) out[d] = (1 - keep) * u[d];
      return;
    }
    Real un = 0;
    for (int d = 0; d < Dim; ++d) un += u[d] * dummy_normal(b, d);
    for (int d = 0; d < Dim; ++d) out[d] = (1 - keep) * un * dummy_normal(b, d);
  }
  KOKKOS_INLINE_FUNCTION bool free_slip(int b) const { return dummy_slip(b) > 0; }
  /// sigma_B: sigma_A (Eq. (4.64), no-slip), or its mirror image R sigma_A R, R = I - 2 n n, on a
  /// free-slip wall, whose shear stress then changes sign across the wall: no shear traction.
  KOKKOS_INLINE_FUNCTION void dummy_stress(int b, const Real (&si)[Dim][Dim], Real (&sb)[Dim][Dim]) const {
    if (!free_slip(b)) {
      for (int a = 0; a < Dim; ++a)
        for (int c = 0; c < Dim; ++c) sb[a][c] = si[a][c];
      return;
    }
    Real r[Dim][Dim], rs[Dim][Dim] = {};
    for (int a = 0; a < Dim; ++a)
      for (int c = 0; c < Dim; ++c) r[a][c] = (a == c ? 1 : 0) - 2 * dummy_normal(b, a) * dummy_normal(b, c);
    for (int a = 0; a < Dim; ++a)
      for (int c = 0; c < Dim; ++c)
        for (int e = 0; e < Dim; ++e) rs[a][c] += r[a][e] * si[e][c];
    for (int a = 0; a < Dim; ++a)
      for (int c = 0; c < Dim; ++c) {
        sb[a][c] = 0;
        for (int e = 0; e < Dim; ++e) sb[a][c] += rs[a][e] * r[e][c];
      }
  }

  KOKKOS_INLINE_FUNCTION void node_terms(const MomentumParameters<Dim>& params, int i, const Real (&si)[Dim][Dim],
                                         Real rho_i, const Vec<Dim>& u_i, Real (&acc)[Dim],
                                         Real (&grad)[Dim][Dim]) const {
    if (active) accumulate_dummy_wall_pairs<Dim>(*this, params, i, si, rho_i, u_i, acc, grad);
  }
  /// Stress-Particle SPH node: sigma_B = sigma_i (the node's interpolated stress), symmetric form
  /// with AV; the velocity gradient lives on the stress-points.
  KOKKOS_INLINE_FUNCTION void node_momentum(const MomentumParameters<Dim>& params, int i, const Real (&si)[Dim][Dim],
                                            Real rho_i, const Vec<Dim>& u_i, Real (&acc)[Dim]) const {
    if (!active) return;
    Real unused[Dim][Dim] = {};
    accumulate_dummy_wall_pairs<Dim>(*this, params, i, si, rho_i, u_i, acc, unused);
  }
  KOKKOS_INLINE_FUNCTION void point_velocity_gradient(int j, const Real (&u_j)[Dim], Real (&grad)[Dim][Dim]) const {
    if (active) accumulate_dummy_velocity_gradient<Dim>(*this, j, u_j, grad);
  }
};

/// 1 - beta of Eq. (4.63): u_B = (1 - beta) u_A for a wall at rest.
KOKKOS_INLINE_FUNCTION Real dummy_velocity_factor(Real d_a, Real d_b, Real beta_max) {
  const Real beta = d_a > 0 ? math::min(beta_max, 1 + d_b / d_a) : beta_max;
  return 1 - beta;
}

/// Distance of every particle to the nearest wall segment (2D).
template <class ExecSpace, class MemorySpace>
void compute_wall_distance(const ExecSpace& exec, const WallSegmentField<MemorySpace>& segments,
                           const VectorField<2, MemorySpace>& position,
                           const nondeduced_t<ScalarField<MemorySpace>>& distance) {
  const int count = static_cast<int>(segments.extent(0));
  Kokkos::parallel_for(
      "spsph::wall_distance", Kokkos::RangePolicy<ExecSpace>(exec, 0, position.extent(0)),
      KOKKOS_LAMBDA(const int i) { distance(i) = distance_to_walls(segments, count, position(i, 0), position(i, 1)); });
}

/// After the targets moved: the target -> dummy list (rebuilt when `rebuild`), its kernel data and
/// the targets' wall distances. `dummy_grid` bins the (fixed) dummy nodes with cell size >= radius.
template <class ExecSpace, class MemorySpace, class Kernel>
void update_dummy_wall_pairs(const ExecSpace& exec, DummyWallPairs<2, MemorySpace>& walls,
                             const VectorField<2, MemorySpace>& target_position,
                             const DummyNodeSet<2, MemorySpace>& dummies, const CellGrid<2, MemorySpace>& dummy_grid,
                             const WallSegmentField<MemorySpace>& segments, const Kernel& kernel, Real radius,
                             bool rebuild) {
  walls.active = dummies.size() > 0;
  if (!walls.active) return;
  walls.dummy_mass = dummies.mass;
  walls.dummy_density = dummies.density;
  walls.dummy_wall_distance = dummies.wall_distance;
  walls.dummy_normal = dummies.normal;
  walls.dummy_slip = dummies.slip;
  if (rebuild || walls.list.num_targets() != target_position.extent(0))
    update_neighbour_list(exec, walls.list, target_position, dummy_grid, radius, SelfPairs::Include);
  update_pair_kernel_cache(exec, walls.list, target_position, dummies.position, kernel, walls.pairs);
  if (walls.target_wall_distance.extent(0) != target_position.extent(0))
    walls.target_wall_distance = ScalarField<MemorySpace>("walls.target_wall_distance", target_position.extent(0));
  compute_wall_distance(exec, segments, target_position, walls.target_wall_distance);
}

/// Standard SPH: adds the dummy pairs of node i to its acceleration (symmetric form with
/// sigma_B = sigma_i, AV with u_iB = beta u_i) and to its velocity gradient (V_B (u_B - u_i) dW).
template <int Dim, class MemorySpace>
KOKKOS_INLINE_FUNCTION void accumulate_dummy_wall_pairs(const DummyWallPairs<Dim, MemorySpace>& walls,
                                                        const MomentumParameters<Dim>& params, int i,
                                                        const Real (&si)[Dim][Dim], Real rho_i, const Vec<Dim>& u_i,
                                                        Real (&acc)[Dim], Real (&grad)[Dim][Dim]) {
  const Real d_a = walls.target_wall_distance(i);
  for (int k = walls.list.begin(i); k < walls.list.end(i); ++k) {
    const int b = walls.list.neighbour(k);
    const Real keep = dummy_velocity_factor(d_a, walls.dummy_wall_distance(b), walls.beta_max);
    Vec<Dim> xij, dw, uib;
    Real r2 = 0, rel[Dim];
    walls.relative_velocity(b, keep, &u_i[0], rel);  // u_i - u_B
    for (int d = 0; d < Dim; ++d) {
      xij[d] = walls.pairs.xij(k, d);
      dw[d] = walls.pairs.grad_w(k, d);
      r2 += xij[d] * xij[d];
      uib[d] = rel[d];
    }
    const Real rho_b = walls.dummy_density(b), m_b = walls.dummy_mass(b);
    Real sb[Dim][Dim];
    walls.dummy_stress(b, si, sb);
    accumulate_momentum_pair<Dim>(params, si, sb, rho_i, rho_b, m_b, uib, xij, r2, dw, dw, acc);
    Vec<Dim> ubi;
    for (int d = 0; d < Dim; ++d) ubi[d] = -uib[d];
    const Real volume = m_b / rho_b;
    for (int a = 0; a < Dim; ++a)
      for (int c = 0; c < Dim; ++c) grad[a][c] += volume * ubi[a] * dw[c];
  }
}

/// Stress-Particle SPH, stress-point j: adds V_B (u_B - u_j) dW_jB to its velocity gradient.
template <int Dim, class MemorySpace>
KOKKOS_INLINE_FUNCTION void accumulate_dummy_velocity_gradient(const DummyWallPairs<Dim, MemorySpace>& walls, int j,
                                                               const Real (&u_j)[Dim], Real (&grad)[Dim][Dim]) {
  const Real d_a = walls.target_wall_distance(j);
  for (int k = walls.list.begin(j); k < walls.list.end(j); ++k) {
    const int b = walls.list.neighbour(k);
    const Real keep = dummy_velocity_factor(d_a, walls.dummy_wall_distance(b), walls.beta_max);
    const Real volume = walls.dummy_mass(b) / walls.dummy_density(b);
    Real rel[Dim];
    walls.relative_velocity(b, keep, u_j, rel);  // u_j - u_B
    const bool slip = walls.free_slip(b);
    for (int a = 0; a < Dim; ++a) {
      const Real du = slip ? -volume * rel[a] : volume * (keep - 1) * u_j[a];  // V_B (u_B - u_j)
      for (int c = 0; c < Dim; ++c) grad[a][c] += du * walls.pairs.grad_w(k, c);
    }
  }
}

}  // namespace spsph
