#pragma once
// Particle shifting of Xu and Yu (2018), thesis Section 4.5.4, Eqs. (4.91)-(4.97): nodes are moved
// from regions of high particle concentration to low concentration, which closes the voids the
// tensile instability opens, and their variables are carried to the new position by a first-order
// Taylor expansion.
//
//   grad C_i = sum_j V_j grad_i W_ij                                          (4.93)
//   dr_i     = -C h |u_i| dt grad C_i,   C = 5                                (4.92)
//   dr_i    <- (I - n_i (x) n_i) dr_i    on free-surface nodes                (4.94)
//   |dr_i|  <= f_max h  (scaled down, direction kept)
//   phi_i'   = phi_i + (grad phi)_i . dr_i   for u, sigma (and one optional scalar)   (4.97)
//
// - grad C_i sums over the material neighbours AND the dummy nodes (DummySources, optional): a wall
//   backed by dummies is not a drop in concentration, so nodes next to it are not pushed into it
//   (shifting moves nodes down the concentration gradient, i.e. outwards at an unbacked face).
// - The normal n_i is the one of the free-surface detection (FreeSurface.hpp, Marrone et al. 2010:
//   the renormalised -grad lambda, which plays the role of Xu and Yu's M_i . grad C_i of
//   Eqs. (4.95)-(4.96)). Only flagged nodes are projected; the thesis also applies (4.94) to the
//   nodes within the support of a surface node, which needs a normal there and is not done here.
//   Passing an empty surface view skips the projection.
// - The cap f_max = 0.1 (of h) is a safeguard, not part of (4.92): the thesis notes that Xu and
//   Yu's law needs no upper shifting limit, unlike the global-dt law of Lind et al. (2012), which
//   caps each shift at a fraction of h; a cap of that kind keeps a large dt or |u| from throwing a
//   node through its neighbours. f_max <= 0 disables it.
// - Taylor gradients: the difference form over material neighbours only (dummies carry wall values
//   that are not the material's field), (grad phi)_i[b] = sum_j V_j (phi_j - phi_i) dW_ij[b],
//   renormalised by default with B_i^-1, B_i[a][c] = sum_j V_j (x_j - x_i)_a dW_ij[c] over the same
//   neighbours (as CspmCorrection.hpp: dW~_b = sum_c dW_c (B^-1)_cb). The renormalised gradient is
//   exact for linear fields at any node, so the correction is too; without it (corrected_gradient =
//   false) the raw SPH gradient is off by the lattice's quadrature error (B != I).
// - Every stress component is corrected, zz included.
//
// Determinism: compute_particle_shift gathers every dr_i and increment into the scratch from the
// unshifted state; apply_particle_shift then adds them in a second kernel. No node ever reads a
// neighbour's shifted value, so the result does not depend on the thread count or order.

#include <spsph/core/Math.hpp>
#include <spsph/core/SmallMatrix.hpp>
#include <spsph/core/StressLayout.hpp>
#include <spsph/core/Types.hpp>
#include <spsph/kernels/FreeSurface.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/ShepardInterpolation.hpp>

#include <cstddef>
#include <stdexcept>
#include <string>

namespace spsph {

struct ParticleShiftingParameters {
  Real coefficient = 5;            // C of Eq. (4.92)
  Real max_shift = Real(0.1);      // cap |dr| <= max_shift * h; <= 0: no cap
  bool corrected_gradient = true;  // renormalise the Taylor gradients (exact for linear fields)
};

/// Per-node shift and variable increments, kept by a phase between steps (resize reallocates only
/// when the node count changes).
template <int Dim, class MemorySpace>
struct ParticleShiftingScratch {
  static constexpr int stress_components = StressLayout<Dim>::count;
  VectorField<Dim, MemorySpace> shift;                              // dr_i
  VectorField<Dim, MemorySpace> velocity_increment;                 // (grad u)_i . dr_i
  ComponentField<stress_components, MemorySpace> stress_increment;  // (grad sigma)_i . dr_i
  ScalarField<MemorySpace> scalar_increment;                        // (grad phi)_i . dr_i (optional field)

  ParticleShiftingScratch() = default;
  explicit ParticleShiftingScratch(std::size_t n) { resize(n); }

  std::size_t size() const { return shift.extent(0); }

  void resize(std::size_t n) {
    if (shift.extent(0) == n && shift.data() != nullptr) return;
    shift = VectorField<Dim, MemorySpace>("spsph::ParticleShifting::shift", n);
    velocity_increment = VectorField<Dim, MemorySpace>("spsph::ParticleShifting::velocity_increment", n);
    stress_increment = ComponentField<stress_components, MemorySpace>("spsph::ParticleShifting::stress_increment", n);
    scalar_increment = ScalarField<MemorySpace>("spsph::ParticleShifting::scalar_increment", n);
  }
};

/// Pass 1 (gather): dr_i and the Taylor increments of u, sigma and (when non-empty) `scalar` for
/// every node, into `scratch` (resized as needed). list: node -> node; dummies: optional ({} for
/// none), used for grad C only; surface/normal: from detect_free_surface (empty surface: no
/// projection). Nothing but the scratch is written. Returns max_i |dr_i|.
template <class ExecSpace, int Dim, class MemorySpace, class Kernel>
Real compute_particle_shift(
    const ExecSpace& exec, const NeighbourList<MemorySpace>& list, const VectorField<Dim, MemorySpace>& position,
    const nondeduced_t<VectorField<Dim, MemorySpace>>& velocity,
    const nondeduced_t<ComponentField<StressLayout<Dim>::count, MemorySpace>>& stress,
    const nondeduced_t<ScalarField<MemorySpace>>& mass, const nondeduced_t<ScalarField<MemorySpace>>& density,
    const nondeduced_t<DummySources<Dim, MemorySpace>>& dummies, const nondeduced_t<FlagField<MemorySpace>>& surface,
    const nondeduced_t<VectorField<Dim, MemorySpace>>& normal, const Kernel& kernel, Real dt,
    const ParticleShiftingParameters& params, ParticleShiftingScratch<Dim, MemorySpace>& scratch,
    const nondeduced_t<ScalarField<MemorySpace>>& scalar = {}) {
  constexpr int NS = StressLayout<Dim>::count;
  const std::size_t n = position.extent(0);
  if (list.num_targets() != n) throw std::invalid_argument("compute_particle_shift: list targets != node count");
  if (dummies.active() && dummies.list.num_targets() != n)
    throw std::invalid_argument("compute_particle_shift: dummy list targets != node count");
  if (velocity.extent(0) != n || stress.extent(0) != n || mass.extent(0) != n || density.extent(0) != n)
    throw std::invalid_argument("compute_particle_shift: node fields must have one entry per node");
  const bool project = surface.extent(0) != 0;
  if (project && (surface.extent(0) != n || normal.extent(0) != n))
    throw std::invalid_argument("compute_particle_shift: surface and normal must have one entry per node");
  const bool use_scalar = scalar.extent(0) != 0;
  if (use_scalar && scalar.extent(0) != n)
    throw std::invalid_argument("compute_particle_shift: the scalar field must have one entry per node");
  scratch.resize(n);

  const bool use_dummies = dummies.active();
  const auto dummy_list = dummies.list;
  const auto dummy_position = dummies.position;
  const auto dummy_mass = dummies.mass;
  const auto dummy_density = dummies.density;
  const auto shift = scratch.shift;
  const auto du = scratch.velocity_increment;
  const auto dsigma = scratch.stress_increment;
  const auto dphi = scratch.scalar_increment;
  const Real h = kernel.h;
  const Real factor = -params.coefficient * h * dt;
  const Real cap = params.max_shift > 0 ? params.max_shift * h : Real(-1);
  const bool corrected = params.corrected_gradient;
  Real max_shift = 0;
  Kokkos::parallel_reduce(
      "spsph::particle_shift", Kokkos::RangePolicy<ExecSpace>(exec, 0, n),
      KOKKOS_LAMBDA(const int i, Real& largest) {
        Real b[Dim][Dim] = {};
        Real grad_u[Dim][Dim] = {};
        Real grad_s[NS][Dim] = {};
        Real grad_p[Dim] = {};
        Vec<Dim> grad_c;
        for (int d = 0; d < Dim; ++d) grad_c[d] = 0;
        for (int k = list.begin(i); k < list.end(i); ++k) {
          const int j = list.neighbour(k);
          const auto pair = pair_geometry<Dim>(position, i, position, j);
          const auto dw = kernel.gradient(pair.xij, pair.r);
          const Real volume = mass(j) / density(j);
          accumulate_renormalisation_pair<Dim>(volume, pair.xij, dw, b);
          for (int c = 0; c < Dim; ++c) grad_c[c] += volume * dw[c];
          for (int a = 0; a < Dim; ++a) {
            const Real diff = volume * (velocity(j, a) - velocity(i, a));
            for (int c = 0; c < Dim; ++c) grad_u[a][c] += diff * dw[c];
          }
          for (int s = 0; s < NS; ++s) {
            const Real diff = volume * (stress(j, s) - stress(i, s));
            for (int c = 0; c < Dim; ++c) grad_s[s][c] += diff * dw[c];
          }
          if (use_scalar) {
            const Real diff = volume * (scalar(j) - scalar(i));
            for (int c = 0; c < Dim; ++c) grad_p[c] += diff * dw[c];
          }
        }
        if (use_dummies)
          accumulate_dummy_concentration_gradient<Dim>(dummy_list, position, i, dummy_position, dummy_mass,
                                                       dummy_density, kernel, grad_c);

        // Shift, Eqs. (4.92)/(4.94), then the cap.
        Real speed2 = 0;
        for (int a = 0; a < Dim; ++a) speed2 += velocity(i, a) * velocity(i, a);
        const Real scale = factor * math::sqrt(speed2);
        Vec<Dim> dr;
        for (int d = 0; d < Dim; ++d) dr[d] = scale * grad_c[d];
        if (project && surface(i)) {
          Real along = 0;
          for (int d = 0; d < Dim; ++d) along += normal(i, d) * dr[d];
          for (int d = 0; d < Dim; ++d) dr[d] -= along * normal(i, d);
        }
        Real length2 = 0;
        for (int d = 0; d < Dim; ++d) length2 += dr[d] * dr[d];
        Real length = math::sqrt(length2);
        if (cap > 0 && length > cap) {
          const Real shrink = cap / length;
          for (int d = 0; d < Dim; ++d) dr[d] *= shrink;
          length = cap;
        }
        if (length > largest) largest = length;

        // Gradient . dr, with dW~_c = sum_e dW_e M_ec: (grad f . dr) = sum_e g_e (M dr)_e.
        Vec<Dim> mdr;
        if (corrected && invert_small_matrix<Dim>(b)) {
          for (int e = 0; e < Dim; ++e) {
            mdr[e] = 0;
            for (int c = 0; c < Dim; ++c) mdr[e] += b[e][c] * dr[c];
          }
        } else {
          mdr = dr;
        }
        for (int a = 0; a < Dim; ++a) {
          Real inc = 0;
          for (int e = 0; e < Dim; ++e) inc += grad_u[a][e] * mdr[e];
          du(i, a) = inc;
        }
        for (int s = 0; s < NS; ++s) {
          Real inc = 0;
          for (int e = 0; e < Dim; ++e) inc += grad_s[s][e] * mdr[e];
          dsigma(i, s) = inc;
        }
        if (use_scalar) {
          Real inc = 0;
          for (int e = 0; e < Dim; ++e) inc += grad_p[e] * mdr[e];
          dphi(i) = inc;
        }
        for (int d = 0; d < Dim; ++d) shift(i, d) = dr[d];
      },
      Kokkos::Max<Real>(max_shift));
  return max_shift;
}

/// Pass 2: x_i += dr_i, u_i += du_i, sigma_i += dsigma_i (and scalar_i += dphi_i when non-empty),
/// from the scratch of compute_particle_shift.
template <class ExecSpace, int Dim, class MemorySpace>
void apply_particle_shift(const ExecSpace& exec, const ParticleShiftingScratch<Dim, MemorySpace>& scratch,
                          const VectorField<Dim, MemorySpace>& position,
                          const nondeduced_t<VectorField<Dim, MemorySpace>>& velocity,
                          const nondeduced_t<ComponentField<StressLayout<Dim>::count, MemorySpace>>& stress,
                          const nondeduced_t<ScalarField<MemorySpace>>& scalar = {}) {
  constexpr int NS = StressLayout<Dim>::count;
  const std::size_t n = position.extent(0);
  if (scratch.size() != n || velocity.extent(0) != n || stress.extent(0) != n)
    throw std::invalid_argument("apply_particle_shift: scratch and node fields must have one entry per node");
  const bool use_scalar = scalar.extent(0) != 0;
  if (use_scalar && scalar.extent(0) != n)
    throw std::invalid_argument("apply_particle_shift: the scalar field must have one entry per node");
  const auto shift = scratch.shift;
  const auto du = scratch.velocity_increment;
  const auto dsigma = scratch.stress_increment;
  const auto dphi = scratch.scalar_increment;
  Kokkos::parallel_for(
      "spsph::apply_particle_shift", Kokkos::RangePolicy<ExecSpace>(exec, 0, n), KOKKOS_LAMBDA(const int i) {
        for (int d = 0; d < Dim; ++d) {
          position(i, d) += shift(i, d);
          velocity(i, d) += du(i, d);
        }
        for (int s = 0; s < NS; ++s) stress(i, s) += dsigma(i, s);
        if (use_scalar) scalar(i) += dphi(i);
      });
  exec.fence();
}

/// compute_particle_shift then apply_particle_shift; returns max_i |dr_i|.
template <class ExecSpace, int Dim, class MemorySpace, class Kernel>
Real shift_particles(const ExecSpace& exec, const NeighbourList<MemorySpace>& list,
                     const VectorField<Dim, MemorySpace>& position,
                     const nondeduced_t<VectorField<Dim, MemorySpace>>& velocity,
                     const nondeduced_t<ComponentField<StressLayout<Dim>::count, MemorySpace>>& stress,
                     const nondeduced_t<ScalarField<MemorySpace>>& mass,
                     const nondeduced_t<ScalarField<MemorySpace>>& density,
                     const nondeduced_t<DummySources<Dim, MemorySpace>>& dummies,
                     const nondeduced_t<FlagField<MemorySpace>>& surface,
                     const nondeduced_t<VectorField<Dim, MemorySpace>>& normal, const Kernel& kernel, Real dt,
                     const ParticleShiftingParameters& params, ParticleShiftingScratch<Dim, MemorySpace>& scratch,
                     const nondeduced_t<ScalarField<MemorySpace>>& scalar = {}) {
  const Real largest = compute_particle_shift(exec, list, position, velocity, stress, mass, density, dummies, surface,
                                              normal, kernel, dt, params, scratch, scalar);
  apply_particle_shift(exec, scratch, position, velocity, stress, scalar);
  return largest;
}

}  // namespace spsph
