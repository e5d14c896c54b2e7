#pragma once
// The options of a Standard SPH phase (StandardSphPhase.hpp): CSPM, artificial stress and
// particle shifting on top of the shared SphSettings.

#include <spsph/kernels/ParticleShifting.hpp>
#include <spsph/solver/SphSettings.hpp>

namespace spsph {

template <int Dim>
struct StandardSphSettings : SphSettings<Dim> {
  bool cspm = false;
  /// Monaghan / Gray artificial stress, Eqs. (4.82)-(4.90) (2D): epsilon (0: off) and exponent n
  /// of f_ij = W(r_ij) / W(dx), dx = lattice_spacing. Between nodes only: a dummy node mirrors its
  /// partner's stress, and the wall already holds the material back.
  Real artificial_stress_epsilon = 0;
  Real artificial_stress_exponent = 2.5;
  /// Xu & Yu (2018) particle shifting after each position update, Eqs. (4.91)-(4.97), with the
  /// free surface found by Marrone et al. (2010) (kernels/FreeSurface.hpp); 2D.
  bool particle_shifting = false;
  ParticleShiftingParameters shifting{};
  /// Where the stage loops take x_ij and grad W_ij (kernels/PairGradients.hpp): a per-step pair
  /// kernel cache (true), or evaluated in place each stage (false). Bitwise the same results.
  bool cache_pair_gradients = true;
};

}  // namespace spsph
