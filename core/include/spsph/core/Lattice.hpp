#pragma once
// Regular lattices of SPH nodes for rectangular (1D: segment, 3D: box) blocks of material, with the
// initial particle volumes of Section 4.2.1: V_0 = dx^Dim inside, Eq. (4.22), halved on every face
// the node lies on, so that edge nodes get 1/2 and corner nodes 1/4 of the interior volume in 2D.
// Mass is m = V_0 rho_0, Eq. (4.21).

#include <spsph/core/NodeSet.hpp>
#include <spsph/core/Types.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>

namespace spsph {

enum class LatticePlacement {
  /// Nodes at origin + i dx, i = 0..count-1: nodes lie on the block's faces (the thesis's default).
  NodeCentred,
  /// Nodes at origin + (i + 1/2) dx: every node owns a full cell of volume dx^Dim.
  CellCentred,
};

template <int Dim>
struct LatticeBlock {
  Vec<Dim> origin{};                // [m] lower corner
  Kokkos::Array<int, Dim> count{};  // nodes per axis
  Real spacing = 0;                 // dx [m]
  Real density = 0;                 // rho_0 [kg/m^3]
  LatticePlacement placement = LatticePlacement::NodeCentred;
  /// Apply the Section 4.2.1 face/corner volume fractions (NodeCentred only); false gives every
  /// node dx^Dim.
  bool face_volume_fractions = true;
  int group = 0;

  std::size_t size() const {
    std::size_t n = 1;
    for (int d = 0; d < Dim; ++d) n *= static_cast<std::size_t>(count[d] > 0 ? count[d] : 0);
    return n;
  }

  void validate() const {
    if (!(spacing > 0))
      throw std::invalid_argument("lattice spacing must be > 0 (got " + std::to_string(spacing) + ")");
    if (!(density > 0))
      throw std::invalid_argument("lattice density must be > 0 (got " + std::to_string(density) + ")");
    for (int d = 0; d < Dim; ++d)
      if (count[d] < 1)
        throw std::invalid_argument("lattice node count on axis " + std::to_string(d) + " must be >= 1 (got " +
                                    std::to_string(count[d]) + ")");
  }
};

/// Fills nodes [offset, offset + block.size()) of a host-accessible NodeSet. Nodes are numbered with
/// the x index fastest. Velocity is zero, density rho_0.
template <int Dim, class MemorySpace>
void fill_lattice_block(const NodeSet<Dim, MemorySpace>& nodes, std::size_t offset, const LatticeBlock<Dim>& block) {
  block.validate();
  const std::size_t n = block.size();
  if (offset + n > nodes.size()) throw std::out_of_range("fill_lattice_block: node set too small");
  const Real shift = block.placement == LatticePlacement::CellCentred ? Real(0.5) : Real(0);
  Real full_volume = 1;
  for (int d = 0; d < Dim; ++d) full_volume *= block.spacing;

  for (std::size_t k = 0; k < n; ++k) {
    std::size_t rest = k;
    Real volume = full_volume;
    std::uint32_t flags = 0;
    const std::size_t p = offset + k;
    for (int d = 0; d < Dim; ++d) {
      const int i = static_cast<int>(rest % static_cast<std::size_t>(block.count[d]));
      rest /= static_cast<std::size_t>(block.count[d]);
      nodes.position(p, d) = block.origin[d] + (i + shift) * block.spacing;
      nodes.velocity(p, d) = 0;
      if (i == 0) flags |= node_flags::face_min(d);
      if (i == block.count[d] - 1) flags |= node_flags::face_max(d);
      const bool on_face = i == 0 || i == block.count[d] - 1;
      if (block.placement == LatticePlacement::NodeCentred && block.face_volume_fractions && on_face &&
          block.count[d] > 1)
        volume *= Real(0.5);
    }
    nodes.mass(p) = volume * block.density;
    nodes.density(p) = block.density;
    nodes.flags(p) = flags;
    nodes.group(p) = block.group;
  }
}

/// A node set holding one lattice block, in MemorySpace.
template <int Dim, class MemorySpace = DefaultMemorySpace>
NodeSet<Dim, MemorySpace> make_lattice_nodes(const LatticeBlock<Dim>& block, const std::string& label = "nodes") {
  block.validate();
  NodeSet<Dim, Kokkos::HostSpace> host(block.size(), label);
  fill_lattice_block(host, 0, block);
  return copy_nodes_to<MemorySpace>(host, label);
}

/// Displaces every position by a uniform random amount in [-amplitude, amplitude] per component.
/// Deterministic for a given seed (splitmix64), independent of backend and thread count.
template <int Dim, class MemorySpace>
void jitter_positions(const VectorField<Dim, MemorySpace>& position, Real amplitude, std::uint64_t seed) {
  auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), position);
  std::uint64_t state = seed;
  auto next_unit = [&state]() {
    state += 0x9e3779b97f4a7c15ull;
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    return static_cast<Real>(z >> 11) * (Real(1) / 9007199254740992.0);  // [0, 1)
  };
  for (std::size_t i = 0; i < host.extent(0); ++i)
    for (int d = 0; d < Dim; ++d) host(i, d) += amplitude * (2 * next_unit() - 1);
  Kokkos::deep_copy(position, host);
}

}  // namespace spsph
