#pragma once
// The boundary treatment a fused stage loop calls after a target's particle sums. A policy is a
// device-copyable struct with these hooks (each adds its terms in place):
//
//   node_terms(params, i, si, rho_i, u_i, acc, grad)  Standard SPH node i: acceleration and
//                                                     velocity gradient
//   node_momentum(params, i, si, rho_i, u_i, acc)     Stress-Particle SPH node i: acceleration
//   point_velocity_gradient(j, u_j, grad)             Stress-Particle SPH stress-point j: velocity
//                                                     gradient
//
// `params` are the stage's momentum parameters for boundary pairs (symmetric form, with AV), si
// the target's in-plane stress block, u_i its stage velocity. NoBoundary (the loops' default) adds
// nothing; DummyWallPairs (DummyWallTerms.hpp) is the rigid no-slip dummy-node wall of Section
// 4.4.1. A moving wall, a free-slip wall or the water phase's dummy pressure is another policy;
// the loops do not change.

#include <spsph/core/Types.hpp>
#include <spsph/kernels/MomentumRate.hpp>

namespace spsph {

template <int Dim>
struct NoBoundary {
  KOKKOS_INLINE_FUNCTION void node_terms(const MomentumParameters<Dim>&, int, const Real (&)[Dim][Dim], Real,
                                         const Vec<Dim>&, Real (&)[Dim], Real (&)[Dim][Dim]) const {}
  KOKKOS_INLINE_FUNCTION void node_momentum(const MomentumParameters<Dim>&, int, const Real (&)[Dim][Dim], Real,
                                            const Vec<Dim>&, Real (&)[Dim]) const {}
  KOKKOS_INLINE_FUNCTION void point_velocity_gradient(int, const Real (&)[Dim], Real (&)[Dim][Dim]) const {}
};

}  // namespace spsph
