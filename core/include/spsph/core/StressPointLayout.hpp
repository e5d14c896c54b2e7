#pragma once
// Initial placement of the stress-points of Stress-Particle SPH around a lattice of nodes
// (thesis Section 4.8.4, "Node-stress-point arrangement", and its "Mass distribution"):
//
//  * inside approach: a fixed set of stress-points inside every virtual quadrilateral of four
//    neighbouring nodes (Figure 4.7: SP1, SP2, SP3; Section 5.4, Figure 5.13: reflected SP2 and
//    SP4);
//  * outside approach: every node owns n_sp stress-points at (+-r_x, +-r_y), r_x = r_y = r = l dx,
//    0 < l <= 1/2, Eq. (4.138) (Figure 4.8, labels of Figure 6.1: IA, IB, IIA-IID, IIIA).
//
// The configurations are defined by the thesis in 2D. In 1D the text defines only the bar of Dyka,
// Randles and Ingel (1995): two stress-points "on either side of each node" (Sections 4.1, 4.8),
// which is what every two-per-node outside configuration reduces to on the x axis. 3D is not
// defined and throws. Generation runs once at set-up, on the host; the result is copied to the
// requested memory space.

#include <spsph/core/Lattice.hpp>
#include <spsph/core/NodeSet.hpp>
#include <spsph/core/StressPointSet.hpp>
#include <spsph/core/Types.hpp>

#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace spsph {

namespace detail {
// Not [[noreturn]] on purpose: callers keep a reachable return after it (no unreachable-statement
// warnings from nvcc's front end).
inline void throw_stress_point_layout_undefined(const std::string& what, const std::string& where) {
  throw std::invalid_argument(what + " is not defined in " + where);
}
}  // namespace detail

/// Stress-points inside each virtual quadrilateral (inside approach). Offsets from the quad's
/// bottom-left node 1, in units of dx; nodes 1, 2, 3, 4 run clockwise from bottom-left
/// (Section 4.8.4).
enum class InsideConfiguration {
  SP1,           // 1: (1/2, 1/2), the centre of nodes 1-4 (Section 4.8.4)
  SP2,           // 2: centroids of the triangles split by the diagonal 2-4: (1/3, 1/3), (2/3, 2/3)
  SP3,           // 3: centroids of (1,2,4), (1,3,4), (2,3,centre): (1/3,1/3), (2/3,1/3), (1/2,5/6)
  SP2Reflected,  // 2: SP2 reflected, diagonal 1-3: (2/3, 1/3), (1/3, 2/3) (Section 5.4)
  SP4,           // 4: SP2 and reflected SP2 together (Section 5.4)
};

/// Stress-points owned by each node (outside approach), at (sx r, sy r) with signs sx, sy = +-1.
enum class OutsideConfiguration {
  IA,    // 1: (+r, +r), right of the node
  IB,    // 1: (-r, +r), left of the node (IA mirrored)
  IIA,   // 2: (-r, -r), (+r, -r): both below
  IIB,   // 2: (+r, +r), (-r, -r): upper-right / lower-left diagonal
  IIC,   // 2: (-r, +r), (+r, +r): both above
  IID,   // 2: (-r, +r), (+r, -r): upper-left / lower-right diagonal
  IIIA,  // 3: (-r, -r), (+r, -r), (+r, +r): IIA plus IA's point (our reading; 2D only)
};

struct StressPointLayoutOptions {
  /// l in r = l dx, Eq. (4.138): 0 < l <= 1/2. The thesis uses r = dx/3 for most runs
  /// (Section 4.8.4).
  Real offset_fraction = 1.0 / 3.0;
};

inline int stress_points_per_quad(InsideConfiguration config) {
  switch (config) {
    case InsideConfiguration::SP1:
      return 1;
    case InsideConfiguration::SP2:
      return 2;
    case InsideConfiguration::SP3:
      return 3;
    case InsideConfiguration::SP2Reflected:
      return 2;
    case InsideConfiguration::SP4:
      return 4;
  }
  throw std::invalid_argument("unknown inside stress-point configuration");
}

inline int stress_points_per_node(OutsideConfiguration config) {
  switch (config) {
    case OutsideConfiguration::IA:
    case OutsideConfiguration::IB:
      return 1;
    case OutsideConfiguration::IIA:
    case OutsideConfiguration::IIB:
    case OutsideConfiguration::IIC:
    case OutsideConfiguration::IID:
      return 2;
    case OutsideConfiguration::IIIA:
      return 3;
  }
  throw std::invalid_argument("unknown outside stress-point configuration");
}

inline std::string to_string(InsideConfiguration config) {
  switch (config) {
    case InsideConfiguration::SP1:
      return "SP1";
    case InsideConfiguration::SP2:
      return "SP2";
    case InsideConfiguration::SP3:
      return "SP3";
    case InsideConfiguration::SP2Reflected:
      return "SP2Reflected";
    case InsideConfiguration::SP4:
      return "SP4";
  }
  throw std::invalid_argument("unknown inside stress-point configuration");
}

inline std::string to_string(OutsideConfiguration config) {
  switch (config) {
    case OutsideConfiguration::IA:
      return "IA";
    case OutsideConfiguration::IB:
      return "IB";
    case OutsideConfiguration::IIA:
      return "IIA";
    case OutsideConfiguration::IIB:
      return "IIB";
    case OutsideConfiguration::IIC:
      return "IIC";
    case OutsideConfiguration::IID:
      return "IID";
    case OutsideConfiguration::IIIA:
      return "IIIA";
  }
  throw std::invalid_argument("unknown outside stress-point configuration");
}

/// "SP1", "SP2", "SP3", "SP2Reflected", "SP4" (exact spelling).
inline InsideConfiguration parse_inside_configuration(const std::string& name) {
  for (auto c : {InsideConfiguration::SP1, InsideConfiguration::SP2, InsideConfiguration::SP3,
                 InsideConfiguration::SP2Reflected, InsideConfiguration::SP4})
    if (name == to_string(c)) return c;
  throw std::invalid_argument("unknown inside stress-point configuration '" + name +
                              "' (allowed: SP1, SP2, SP3, SP2Reflected, SP4)");
}

/// "IA", "IB", "IIA", "IIB", "IIC", "IID", "IIIA" (exact spelling).
inline OutsideConfiguration parse_outside_configuration(const std::string& name) {
  for (auto c :
       {OutsideConfiguration::IA, OutsideConfiguration::IB, OutsideConfiguration::IIA, OutsideConfiguration::IIB,
        OutsideConfiguration::IIC, OutsideConfiguration::IID, OutsideConfiguration::IIIA})
    if (name == to_string(c)) return c;
  throw std::invalid_argument("unknown outside stress-point configuration '" + name +
                              "' (allowed: IA, IB, IIA, IIB, IIC, IID, IIIA)");
}

/// Offsets of the stress-points of one quad from its bottom-left node, in units of dx, in the
/// order the generator writes them.
///
/// 2D, from the text of Section 4.8.4 (Figure 4.7 itself is an image): SP1 at the quad centre; SP2
/// at the centroids of triangles (1,2,4) and (2,3,4); SP3 at the centroids of (1,2,4), (1,3,4) and
/// (2,3,quad centre). Note the first two SP3 triangles overlap (both contain node 1 and 4): the
/// text says so literally and the spec table follows it, so this does too. Reflected SP2
/// (Section 5.4, "horizontally reflected"): reflecting SP2 about either the vertical or the
/// horizontal mid-line of the quad gives the same set, (2/3,1/3) and (1/3,2/3), so that phrase is
/// not ambiguous. SP4 is SP2 followed by reflected SP2 (Section 5.4, Figure 5.13).
///
/// 1D (not in the text for the inside approach): SP1 puts one stress-point midway between each pair
/// of nodes, as in Figure 4.1a; SP2 splits each segment in thirds, the x-projection of the 2D SP2
/// (its interior then equals two stress-points at +-dx/3 on either side of every node, the 1D
/// analogue of Section 4.8.4's IIB = SP2). SP3, SP2Reflected and SP4 have no 1D meaning and throw.
template <int Dim>
std::vector<Vec<Dim>> inside_stress_point_offsets(InsideConfiguration config) {
  static_assert(Dim >= 1 && Dim <= 3, "Dim must be 1, 2 or 3");
  std::vector<Vec<Dim>> out;
  if constexpr (Dim == 3) {
    detail::throw_stress_point_layout_undefined("inside stress-point configuration " + to_string(config), "3D");
  } else if constexpr (Dim == 1) {
    switch (config) {
      case InsideConfiguration::SP1:
        out = {Vec<1>{{0.5}}};
        break;
      case InsideConfiguration::SP2:
        out = {Vec<1>{{1.0 / 3.0}}, Vec<1>{{2.0 / 3.0}}};
        break;
      default:
        detail::throw_stress_point_layout_undefined("inside stress-point configuration " + to_string(config),
                                                    "1D (allowed: SP1, SP2)");
    }
  } else {
    const Real t = 1.0 / 3.0, tt = 2.0 / 3.0;
    switch (config) {
      case InsideConfiguration::SP1:
        out = {Vec<2>{{0.5, 0.5}}};
        break;
      case InsideConfiguration::SP2:
        out = {Vec<2>{{t, t}}, Vec<2>{{tt, tt}}};
        break;
      case InsideConfiguration::SP3:
        out = {Vec<2>{{t, t}}, Vec<2>{{tt, t}}, Vec<2>{{0.5, 5.0 / 6.0}}};
        break;
      case InsideConfiguration::SP2Reflected:
        out = {Vec<2>{{tt, t}}, Vec<2>{{t, tt}}};
        break;
      case InsideConfiguration::SP4:
        out = {Vec<2>{{t, t}}, Vec<2>{{tt, tt}}, Vec<2>{{tt, t}}, Vec<2>{{t, tt}}};
        break;
    }
  }
  return out;
}

/// Signs (sx, sy) of the offsets (sx r, sy r) of the stress-points owned by one node, in the order
/// the generator writes them.
///
/// 2D, from the spec table (the Chapter 6 text describing Figure 6.1, Sections 6.2 and 6.5): IIA
/// two below, IIB upper-right/lower-left, IIC two above (Section 6.2: "two stress-points above each
/// node on either side"), IID upper-left/lower-right. IA and IB: the text only says that there is
/// one stress-point per node and that they differ by "which side of the node the stress-point is
/// positioned" (Section 6.2, Figure 6.4); which is which is not stated. Chosen here: IA = (+r, +r),
/// the single stress-point drawn with positive r_x, r_y in Figure 4.8a (Section 4.8.4) and the
/// upper-right point that IIB shares; IB = (-r, +r), its mirror image, so that the two differ only
/// in the side of the node. IIIA: the text says only "three stress-points per node" (Section 6.3)
/// and Figure 6.1 is an image. Chosen here: three of the four (+-r, +-r) corners of Eq. (4.138),
/// the rule every other outside configuration follows (Figure 4.8's four-per-node layout is all
/// four corners), namely IIA's two points below the node plus IA's upper-right one, (-r, -r),
/// (+r, -r), (+r, +r).
///
/// 1D: the offsets are the x components, so IA = +r, IB = -r and every two-per-node configuration
/// is the Dyka (1995) bar, one stress-point on either side of each node at -r and +r
/// (Sections 4.1, 4.8). IIIA would put two stress-points on the same spot in 1D and throws.
template <int Dim>
std::vector<Vec<Dim>> outside_stress_point_signs(OutsideConfiguration config) {
  static_assert(Dim >= 1 && Dim <= 3, "Dim must be 1, 2 or 3");
  std::vector<Vec<Dim>> out;
  if constexpr (Dim == 3) {
    detail::throw_stress_point_layout_undefined("outside stress-point configuration " + to_string(config), "3D");
  } else if constexpr (Dim == 1) {
    switch (config) {
      case OutsideConfiguration::IA:
        out = {Vec<1>{{1}}};
        break;
      case OutsideConfiguration::IB:
        out = {Vec<1>{{-1}}};
        break;
      case OutsideConfiguration::IIIA:
        detail::throw_stress_point_layout_undefined("outside stress-point configuration IIIA",
                                                    "1D (allowed: IA, IB, IIA, IIB, IIC, IID)");
        break;
      default:
        out = {Vec<1>{{-1}}, Vec<1>{{1}}};
        break;
    }
  } else {
    switch (config) {
      case OutsideConfiguration::IA:
        out = {Vec<2>{{1, 1}}};
        break;
      case OutsideConfiguration::IB:
        out = {Vec<2>{{-1, 1}}};
        break;
      case OutsideConfiguration::IIA:
        out = {Vec<2>{{-1, -1}}, Vec<2>{{1, -1}}};
        break;
      case OutsideConfiguration::IIB:
        out = {Vec<2>{{1, 1}}, Vec<2>{{-1, -1}}};
        break;
      case OutsideConfiguration::IIC:
        out = {Vec<2>{{-1, 1}}, Vec<2>{{1, 1}}};
        break;
      case OutsideConfiguration::IID:
        out = {Vec<2>{{-1, 1}}, Vec<2>{{1, -1}}};
        break;
      case OutsideConfiguration::IIIA:
        out = {Vec<2>{{-1, -1}}, Vec<2>{{1, -1}}, Vec<2>{{1, 1}}};
        break;
    }
  }
  return out;
}

/// Inside approach: one set of stress-points in every virtual quad of the lattice block
/// (count[d] >= 2 on every axis; quads are formed by neighbouring nodes, so a CellCentred block
/// works too). Stress-points are numbered quad by quad (x index fastest, as the nodes), then in the
/// order of inside_stress_point_offsets.
///
/// Mass (Section 4.8.4): each stress-point gets the mass of an interior node, rho_0 dx^Dim
/// (Eqs. (4.21)-(4.22)), divided by the number of stress-points per quad. The boundary node masses
/// are not used, and the thesis notes that the stress-point total is then not exactly the node
/// total, Eq. (4.139). (For one rectangular node-centred block with the Section 4.2.1 edge/corner
/// fractions the two totals happen to coincide, both being rho_0 times the block's area; they
/// differ without those fractions, for cell-centred blocks and for blocks that share boundaries.)
/// Density rho_0, zero velocity, stress and plastic strain, owner = -1.
template <int Dim, class MemorySpace = DefaultMemorySpace>
StressPointSet<Dim, MemorySpace> make_inside_stress_points(const LatticeBlock<Dim>& block, InsideConfiguration config,
                                                           const std::string& label = "stress_points") {
  const auto offsets = inside_stress_point_offsets<Dim>(config);  // throws in 3D
  block.validate();
  for (int d = 0; d < Dim; ++d)
    if (block.count[d] < 2)
      throw std::invalid_argument("inside stress-points need >= 2 nodes on axis " + std::to_string(d) + " (got " +
                                  std::to_string(block.count[d]) + ")");

  std::size_t quads = 1;
  for (int d = 0; d < Dim; ++d) quads *= static_cast<std::size_t>(block.count[d] - 1);
  const std::size_t per_quad = offsets.size();
  const std::size_t n = quads * per_quad;

  Real interior_mass = block.density;
  for (int d = 0; d < Dim; ++d) interior_mass *= block.spacing;
  const Real sp_mass = interior_mass / static_cast<Real>(per_quad);
  const Real shift = block.placement == LatticePlacement::CellCentred ? Real(0.5) : Real(0);

  StressPointSet<Dim, MemorySpace> sp(n, label);
  auto position = Kokkos::create_mirror_view(sp.position);
  auto mass = Kokkos::create_mirror_view(sp.mass);
  auto density = Kokkos::create_mirror_view(sp.density);
  for (std::size_t q = 0; q < quads; ++q) {
    Vec<Dim> corner{};
    std::size_t rest = q;
    for (int d = 0; d < Dim; ++d) {
      const std::size_t cells = static_cast<std::size_t>(block.count[d] - 1);
      corner[d] = static_cast<Real>(rest % cells) + shift;
      rest /= cells;
    }
    for (std::size_t k = 0; k < per_quad; ++k) {
      const std::size_t p = q * per_quad + k;
      for (int d = 0; d < Dim; ++d) position(p, d) = block.origin[d] + (corner[d] + offsets[k][d]) * block.spacing;
      mass(p) = sp_mass;
      density(p) = block.density;
    }
  }
  Kokkos::deep_copy(sp.position, position);
  Kokkos::deep_copy(sp.mass, mass);
  Kokkos::deep_copy(sp.density, density);
  return sp;
}

/// Outside approach: stress_points_per_node(config) stress-points owned by every node of `nodes`
/// (any memory space), at node position + (sx r, sy r), r = l dx, Eq. (4.138). Stress-points are
/// numbered node by node, stress-point k of node i at index i n_sp + k.
///
/// Mass (Section 4.8.4): owner mass / n_sp, so the stress-point total equals the node total
/// exactly, Eq. (4.139). Density: the owner's. Velocity: the owner's (as for the two stress-points
/// of a node in the 1D method, Section 4.8). Stress and plastic strain zero, owner = node index.
template <int Dim, class MemorySpace = DefaultMemorySpace, class NodeMemorySpace>
StressPointSet<Dim, MemorySpace> make_outside_stress_points(const NodeSet<Dim, NodeMemorySpace>& nodes, Real dx,
                                                            OutsideConfiguration config,
                                                            const StressPointLayoutOptions& options = {},
                                                            const std::string& label = "stress_points") {
  const auto signs = outside_stress_point_signs<Dim>(config);  // throws in 3D
  if (!(dx > 0)) throw std::invalid_argument("stress-point layout: dx must be > 0 (got " + std::to_string(dx) + ")");
  const Real l = options.offset_fraction;
  if (!(l > 0 && l <= Real(0.5))) {
    std::ostringstream msg;
    msg << "stress-point offset_fraction l must satisfy 0 < l <= 1/2, Eq. (4.138) (got " << l << ")";
    throw std::invalid_argument(msg.str());
  }
  const Real r = l * dx;

  const auto node_position = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), nodes.position);
  const auto node_velocity = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), nodes.velocity);
  const auto node_mass = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), nodes.mass);
  const auto node_density = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), nodes.density);

  const std::size_t per_node = signs.size();
  const std::size_t n = nodes.size() * per_node;
  StressPointSet<Dim, MemorySpace> sp(n, label);
  auto position = Kokkos::create_mirror_view(sp.position);
  auto velocity = Kokkos::create_mirror_view(sp.velocity);
  auto mass = Kokkos::create_mirror_view(sp.mass);
  auto density = Kokkos::create_mirror_view(sp.density);
  auto owner = Kokkos::create_mirror_view(sp.owner);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    for (std::size_t k = 0; k < per_node; ++k) {
      const std::size_t p = i * per_node + k;
      for (int d = 0; d < Dim; ++d) {
        position(p, d) = node_position(i, d) + signs[k][d] * r;
        velocity(p, d) = node_velocity(i, d);
      }
      mass(p) = node_mass(i) / static_cast<Real>(per_node);
      density(p) = node_density(i);
      owner(p) = static_cast<int>(i);
    }
  }
  Kokkos::deep_copy(sp.position, position);
  Kokkos::deep_copy(sp.velocity, velocity);
  Kokkos::deep_copy(sp.mass, mass);
  Kokkos::deep_copy(sp.density, density);
  Kokkos::deep_copy(sp.owner, owner);
  return sp;
}

}  // namespace spsph
