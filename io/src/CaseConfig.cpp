#include <spsph/io/CaseConfig.hpp>
#include <spsph/io/Names.hpp>

namespace spsph::io {

const char* to_string(Method m) { return m == Method::StandardSph ? "standard_sph" : "stress_particle_sph"; }

const char* to_string(MaterialModel m) {
  switch (m) {
    case MaterialModel::LinearElastic:
      return "linear_elastic";
    case MaterialModel::DruckerPrager:
      return "drucker_prager";
    case MaterialModel::PerzynaVonMises:
      return "perzyna_von_mises";
  }
  return "unknown";
}

const char* to_string(DensityMode m) { return m == DensityMode::Constant ? "constant" : "continuity"; }

const char* to_string(StressPointApproach a) { return a == StressPointApproach::Inside ? "inside" : "outside"; }

const char* to_string(StressPointTransfer t) {
  switch (t) {
    case StressPointTransfer::Shepard:
      return "shepard";
    case StressPointTransfer::Average:
      return "average";
    case StressPointTransfer::Mls:
      return "mls";
    case StressPointTransfer::OwnerAverage:
      return "owner_average";
  }
  return "unknown";
}

const char* to_string(StressPointCspm c) {
  switch (c) {
    case StressPointCspm::Both:
      return "both";
    case StressPointCspm::Divergence:
      return "divergence";
    case StressPointCspm::VelocityGradient:
      return "velocity_gradient";
  }
  return "unknown";
}

const char* to_string(StressPointMotionRule m) {
  switch (m) {
    case StressPointMotionRule::Fixed:
      return "fixed";
    case StressPointMotionRule::FollowNode:
      return "follow_node";
    case StressPointMotionRule::InterpolatedVelocity:
      return "interpolated_velocity";
    case StressPointMotionRule::ConcentrationCriterion:
      return "concentration_criterion";
    case StressPointMotionRule::VelocityVector:
      return "velocity_vector";
  }
  return "unknown";
}

}  // namespace spsph::io
