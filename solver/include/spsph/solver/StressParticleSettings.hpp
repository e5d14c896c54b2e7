#pragma once
// The options of a Stress-Particle SPH phase (StressParticlePhase.hpp): the node <-> stress-point
// transfer, CSPM, and the stress-point motion rules and adaptations of Sections 4.9 and 6.0.

#include <spsph/kernels/InterpolationMethod.hpp>
#include <spsph/kernels/StressPointAdaptation.hpp>
#include <spsph/solver/SphSettings.hpp>

namespace spsph {

enum class StressPointMotion {
  Fixed,                   // positions never change
  FollowNode,              // x_sp = x_owner + d_sp, d_sp the initial offset (outside approach)
  InterpolatedVelocity,    // x_sp += dt (u_sp^n + u_sp^{n+1}) / 2, u_sp interpolated from the nodes
  ConcentrationCriterion,  // InterpolatedVelocity, with a reset to the initial offsets where C_i < C_tol C_i^0
  VelocityVector,          // 2 per node at x_i +- (r_x, r_y) along u_i, with the motion filter (2D)
};

enum class NodeStressPointTransfer {
  Interpolation,  // Average, SPH-CSPM (Shepard) or MLS, per StressParticleSettings::interpolation
  OwnerAverage,   // outside approach: owner's velocity, mean of owned stresses (Dyka 1995 in 1D)
};

template <int Dim>
struct StressParticleSettings : SphSettings<Dim> {
  StressParticleSettings() { this->update_positions = false; }  // the Chapter 5 cases stay put
  bool cspm_divergence = false;                                 // CSPM-corrected stress divergence on the nodes
  bool cspm_velocity_gradient = false;                          // CSPM-corrected velocity gradient on the stress-points
  NodeStressPointTransfer transfer = NodeStressPointTransfer::Interpolation;
  InterpolationMethod interpolation = InterpolationMethod::Shepard;  // the thesis's default (Section 4.8.3)
  int points_per_node = 0;                                           // OwnerAverage: stress-points per node
  StressPointMotion point_motion = StressPointMotion::Fixed;         // must not be Fixed when nodes move
  /// InterpolatedVelocity / ConcentrationCriterion with xsph_epsilon > 0: the stress-points move
  /// with the XSPH velocity of the nodes, interpolated (the thesis updates "the node and
  /// stress-point positions via the XSPH method", Fig. 5.26); false: with their own interpolated
  /// velocity by Eq. (4.113), whatever the nodes do.
  bool point_xsph = true;
  /// Nodes with no stress-point neighbour get zero velocity (the inside approach's remedy for
  /// isolated nodes, Fig. 5.20).
  bool zero_isolated_node_velocity = true;
  Real concentration_threshold = 0.8;  // ConcentrationCriterion: C_tol / C_i^0 (the thesis adopts 0.8)
  // VelocityVector: offset r [m] along u (staggering fix: components below dx/5 grow by dx/3, with
  // dx = lattice_spacing), and the motion filter: re-orient nodes that moved more than
  // motion_filter_distance [m] over the last motion_filter_steps steps (thesis: 0.125 dx, 1000).
  Real velocity_vector_radius = 0;
  Real motion_filter_distance = 0;
  int motion_filter_steps = 1;
  /// Outside approach with moving nodes: boundary (B) and isolated-node (C) adaptation, Section 6.0.
  StressPointAdaptation adaptation{};
};

}  // namespace spsph
