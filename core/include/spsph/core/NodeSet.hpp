#pragma once
// SPH nodes: the particles that carry velocity (and mass) in Stress-Particle SPH, and every field in
// Standard SPH. Structure of arrays on Kokkos Views, templated on dimension and memory space.

#include <spsph/core/Types.hpp>

#include <cstddef>
#include <string>

namespace spsph {

/// Bits of NodeSet::flags. The lattice generators mark the nodes on each face of a block so that
/// boundary groups (fixed, symmetric, traction-free) can be selected from them.
namespace node_flags {
constexpr std::uint32_t face_min(int d) { return 1u << (2 * d); }      // x-, y-, z- face
constexpr std::uint32_t face_max(int d) { return 1u << (2 * d + 1); }  // x+, y+, z+ face
constexpr std::uint32_t any_face = 0x3fu;
}  // namespace node_flags

template <int Dim, class MemorySpace = DefaultMemorySpace>
struct NodeSet {
  static constexpr int dim = Dim;
  using memory_space = MemorySpace;

  VectorField<Dim, MemorySpace> position;
  VectorField<Dim, MemorySpace> velocity;
  ScalarField<MemorySpace> mass;
  ScalarField<MemorySpace> density;
  FlagField<MemorySpace> flags;   // node_flags bits
  IndexField<MemorySpace> group;  // block / material id

  NodeSet() = default;
  explicit NodeSet(std::size_t n, const std::string& label = "nodes")
      : position(label + ".position", n),
        velocity(label + ".velocity", n),
        mass(label + ".mass", n),
        density(label + ".density", n),
        flags(label + ".flags", n),
        group(label + ".group", n) {}

  std::size_t size() const { return position.extent(0); }
};

/// The same nodes in another memory space (e.g. a host-built set moved to the device).
template <class MemorySpace, int Dim, class SourceSpace>
NodeSet<Dim, MemorySpace> copy_nodes_to(const NodeSet<Dim, SourceSpace>& source, const std::string& label = "nodes") {
  NodeSet<Dim, MemorySpace> nodes(source.size(), label);
  Kokkos::deep_copy(nodes.position, source.position);
  Kokkos::deep_copy(nodes.velocity, source.velocity);
  Kokkos::deep_copy(nodes.mass, source.mass);
  Kokkos::deep_copy(nodes.density, source.density);
  Kokkos::deep_copy(nodes.flags, source.flags);
  Kokkos::deep_copy(nodes.group, source.group);
  return nodes;
}

}  // namespace spsph
