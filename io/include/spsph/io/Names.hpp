#pragma once
// Names of the case-file enumerations, as written in case files and output metadata: one table per
// closed choice (NameTable.hpp), read by the case-file parser, to_string and the error messages.

#include <spsph/io/CaseConfig.hpp>
#include <spsph/io/NameTable.hpp>

#include <array>

namespace spsph::io {

inline constexpr std::array<Named<Method>, 3> kMethodNames{{
    {Method::StandardSph, "standard_sph"},
    {Method::StressParticleSph, "stress_particle_sph"},
    {Method::WeaklyCompressibleSph, "wcsph"},
}};

inline constexpr std::array<Named<MaterialModel>, 4> kMaterialModelNames{{
    {MaterialModel::LinearElastic, "linear_elastic"},
    {MaterialModel::DruckerPrager, "drucker_prager"},
    {MaterialModel::PerzynaVonMises, "perzyna_von_mises"},
    {MaterialModel::Water, "water"},
}};

inline constexpr std::array<Named<DragLawChoice>, 3> kDragLawNames{{
    {DragLawChoice::None, "none"},
    {DragLawChoice::Quadratic, "quadratic"},
    {DragLawChoice::Linear, "linear"},
}};

inline constexpr std::array<Named<InitialPressure>, 2> kInitialPressureNames{{
    {InitialPressure::Zero, "zero"},
    {InitialPressure::Hydrostatic, "hydrostatic"},
}};

inline constexpr std::array<Named<DensityMode>, 2> kDensityModeNames{{
    {DensityMode::Constant, "constant"},
    {DensityMode::Continuity, "continuity"},
}};

inline constexpr std::array<Named<Placement>, 2> kPlacementNames{{
    {Placement::NodeCentred, "node_centred"},
    {Placement::CellCentred, "cell_centred"},
}};

inline constexpr std::array<Named<StressPointApproach>, 2> kStressPointApproachNames{{
    {StressPointApproach::Inside, "inside"},
    {StressPointApproach::Outside, "outside"},
}};

/// stress_points.interpolation.
inline constexpr std::array<Named<StressPointTransfer>, 4> kStressPointTransferNames{{
    {StressPointTransfer::Shepard, "shepard"},
    {StressPointTransfer::Average, "average"},
    {StressPointTransfer::Mls, "mls"},
    {StressPointTransfer::OwnerAverage, "owner_average"},
}};

inline constexpr std::array<Named<StressPointCspm>, 3> kStressPointCspmNames{{
    {StressPointCspm::Both, "both"},
    {StressPointCspm::Divergence, "divergence"},
    {StressPointCspm::VelocityGradient, "velocity_gradient"},
}};

inline constexpr std::array<Named<StressPointMotionRule>, 5> kStressPointMotionNames{{
    {StressPointMotionRule::Fixed, "fixed"},
    {StressPointMotionRule::FollowNode, "follow_node"},
    {StressPointMotionRule::InterpolatedVelocity, "interpolated_velocity"},
    {StressPointMotionRule::ConcentrationCriterion, "concentration_criterion"},
    {StressPointMotionRule::VelocityVector, "velocity_vector"},
}};

/// method.kernel (kept as a string in MethodConfig; the solver maps it to its kernel type).
inline constexpr std::array<Spelling, 2> kKernelNames{{{"cubic_spline"}, {"wendland_c2"}}};

/// A stress_points.configuration and the approach it belongs to (Figure 4.8, Figure 6.1).
struct StressPointLayoutName {
  StressPointApproach approach;
  const char* name;
  int per_node;  // outside: stress-points owned by each node; inside: 0 (they belong to the quads)
};

inline constexpr std::array<StressPointLayoutName, 12> kStressPointLayoutNames{{
    {StressPointApproach::Inside, "SP1", 0},
    {StressPointApproach::Inside, "SP2", 0},
    {StressPointApproach::Inside, "SP3", 0},
    {StressPointApproach::Inside, "SP2_reflected", 0},
    {StressPointApproach::Inside, "SP4", 0},
    {StressPointApproach::Outside, "IA", 1},
    {StressPointApproach::Outside, "IB", 1},
    {StressPointApproach::Outside, "IIA", 2},
    {StressPointApproach::Outside, "IIB", 2},
    {StressPointApproach::Outside, "IIC", 2},
    {StressPointApproach::Outside, "IID", 2},
    {StressPointApproach::Outside, "IIIA", 3},
}};

/// A probe.field and the smallest dim it exists in.
struct ProbeFieldName {
  const char* name;
  int min_dim;
  bool nodes_only = false;  // a node quantity (displacement): not on the stress_points set
};

inline constexpr std::array<ProbeFieldName, 15> kProbeFieldNames{{
    {"ux", 1},
    {"uy", 2},
    {"uz", 3},
    {"sxx", 1},
    {"syy", 2},
    {"szz", 2},
    {"sxy", 2},
    {"eps_p", 1},
    {"x", 1},
    {"y", 2},
    {"z", 3},
    {"disp_x", 1, true},
    {"disp_y", 2, true},
    {"disp_z", 3, true},
    {"disp", 1, true},
}};

/// probe.set.
inline constexpr std::array<Spelling, 2> kProbeSetNames{{{"nodes"}, {"stress_points"}}};

const char* to_string(Method m);
const char* to_string(MaterialModel m);
const char* to_string(DensityMode m);
const char* to_string(Placement p);
const char* to_string(StressPointApproach a);
const char* to_string(StressPointTransfer t);
const char* to_string(StressPointCspm c);
const char* to_string(StressPointMotionRule m);
const char* to_string(DragLawChoice d);

}  // namespace spsph::io
