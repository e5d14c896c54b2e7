#pragma once
// The method options every SPH phase shares: time step, smoothing length, artificial viscosity,
// damping, gravity and its ramp, motion, the Verlet skin and the density mode. StandardSphSettings and
// StressParticleSettings add their own.

#include <spsph/core/Math.hpp>
#include <spsph/core/Types.hpp>
#include <spsph/kernels/MomentumRate.hpp>

namespace spsph {

template <int Dim>
struct SphSettings {
  Real dt = 0;                // [s]
  Real smoothing_length = 0;  // h [m]
  Real av_alpha = 0, av_beta = 0;
  Real av_sound_speed = 0;  // c in the AV [m/s]; 0: the material's sqrt(E / rho)
  Real damping = 0;         // mu_d [1/s]
  Vec<Dim> gravity{};
  Real gravity_ramp_time = 0;  // [s]; 0: full gravity from t = 0
  /// Move the nodes once per step (Eq. (4.113), or XSPH (4.115) with xsph_epsilon > 0).
  bool update_positions = true;
  Real xsph_epsilon = 0;
  /// Verlet skin, as a fraction of the kernel support (VerletSkin.hpp; moving positions only).
  Real neighbour_skin = 0.1;
  /// The initial particle spacing dx [m], for the terms that scale with it (artificial stress,
  /// the velocity-vector stress-points).
  Real lattice_spacing = 0;
  /// Evolve the node density by the continuity equation, Eq. (4.27) (in a two-phase soil, Eq.
  /// (8.34) times rho_s: phi_s evolves); false: constant density.
  bool continuity_density = false;
};

/// The node-momentum parameters of one RK4 stage at time t: AV constants, damping, and gravity
/// with its optional linear ramp over gravity_ramp_time. sound_speed: the material's.
template <int Dim>
MomentumParameters<Dim> stage_momentum_parameters(const SphSettings<Dim>& settings, Real sound_speed, Real time) {
  MomentumParameters<Dim> params;
  params.av_alpha = settings.av_alpha;
  params.av_beta = settings.av_beta;
  params.sound_speed = settings.av_sound_speed > 0 ? settings.av_sound_speed : sound_speed;
  params.smoothing_length = settings.smoothing_length;
  params.damping = settings.damping;
  const Real ramp = settings.gravity_ramp_time > 0 ? math::min(Real(1), time / settings.gravity_ramp_time) : Real(1);
  for (int d = 0; d < Dim; ++d) params.body_force[d] = ramp * settings.gravity[d];
  return params;
}

}  // namespace spsph
