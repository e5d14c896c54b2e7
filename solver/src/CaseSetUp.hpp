#pragma once
// Case -> particles: the pieces every method's set-up shares (solver/src only). Node lattices,
// boundary constraints, walls, stress-points and materials of a CaseConfig; the templates are
// instantiated for 1D, 2D and 3D in their .cpp files.

#include <spsph/core/DummyNodeSet.hpp>
#include <spsph/core/Lattice.hpp>
#include <spsph/core/NodeSet.hpp>
#include <spsph/core/StressPointSet.hpp>
#include <spsph/core/materials/LinearElastic.hpp>
#include <spsph/core/materials/TaitWater.hpp>
#include <spsph/io/CaseConfig.hpp>
#include <spsph/kernels/NodeConstraints.hpp>
#include <spsph/solver/DummyWalls.hpp>
#include <spsph/solver/RunCase.hpp>
#include <spsph/solver/SphSettings.hpp>

#include <iosfwd>

namespace spsph::setup {

using Exec = DefaultExecSpace;
using MS = Exec::memory_space;

/// The nodes (host copy for the walls' lattice origin, device copy for the phase) and the boundary
/// constraints of a case; logs the size of each boundary group.
template <int Dim>
struct NodeSetUp {
  NodeSet<Dim, Kokkos::HostSpace> host_nodes;
  NodeSet<Dim, MS> nodes;
  NodeConstraints<Dim, MS> constraints;
};

template <int Dim>
NodeSetUp<Dim> set_up_nodes(const io::CaseConfig& config, std::ostream* log);

/// The lattice of [[block]] number b (its nodes are group b).
template <int Dim>
LatticeBlock<Dim> lattice_block(const io::CaseConfig& config, std::size_t b) {
  const auto& bc = config.blocks[b];
  LatticeBlock<Dim> block;
  for (int d = 0; d < Dim; ++d) {
    block.origin[d] = bc.origin[d];
    block.count[d] = bc.count[d];
  }
  block.spacing = config.dx;
  block.density = config.material.density;
  block.placement =
      bc.placement == io::Placement::CellCentred ? LatticePlacement::CellCentred : LatticePlacement::NodeCentred;
  block.face_volume_fractions = bc.face_volume_fractions;
  block.group = static_cast<int>(b);
  return block;
}

/// The dummy-node walls of a case ([[wall]]), on the node lattice of the first node, with a dummy
/// grid for queries up to `radius` (support plus the Verlet skin). Empty without walls.
template <int Dim>
DummyWalls<Dim, MS> build_walls(const io::CaseConfig& config, const NodeSet<Dim, Kokkos::HostSpace>& host_nodes,
                                Real radius, std::ostream* log);

/// The stress-points of a stress_particle_sph case (inside quads of every block, or owned by the
/// nodes outside).
template <int Dim>
StressPointSet<Dim, MS> build_stress_points(const io::CaseConfig& config, const NodeSet<Dim, MS>& nodes);

/// The settings every phase shares: dt, h, AV, damping, gravity and its ramp, motion, dx.
template <int Dim>
void set_common_settings(const io::CaseConfig& config, SphSettings<Dim>& settings);

LinearElastic make_elastic(const io::MaterialConfig& m);
/// Tait's equation of state of material.model = "water".
TaitWater make_water(const io::MaterialConfig& m);
/// Whether a wcsph case starts hydrostatic (method.initial_pressure; by default unless gravity is
/// ramped up from zero).
bool hydrostatic_start(const io::CaseConfig& config);
double smoothing_length(const io::CaseConfig& config);
/// The signal speed of the Courant condition: the material's sqrt(E / rho), or the AV's c when
/// that is larger (Bui et al. 2008 and the thesis take c = 600 m/s for the soil cases).
double sound_speed(const io::CaseConfig& config);

}  // namespace spsph::setup
