#pragma once
// Stress-points: the second particle set of Stress-Particle SPH, carrying stress and plastic strain
// (Section 4.4). Velocity here is the value interpolated from the nodes at each RK4 stage.

#include <spsph/core/StressLayout.hpp>
#include <spsph/core/Types.hpp>

#include <cstddef>
#include <string>

namespace spsph {

template <int Dim, class MemorySpace = DefaultMemorySpace>
struct StressPointSet {
  static constexpr int dim = Dim;
  static constexpr int stress_components = StressLayout<Dim>::count;
  using memory_space = MemorySpace;

  VectorField<Dim, MemorySpace> position;
  VectorField<Dim, MemorySpace> velocity;  // interpolated from the nodes
  ComponentField<StressLayout<Dim>::count, MemorySpace> stress;
  ScalarField<MemorySpace> plastic_strain;  // accumulated equivalent plastic strain
  ScalarField<MemorySpace> mass;
  ScalarField<MemorySpace> density;
  /// Node that owns the stress-point in the outside approach (Section 4.4.2); -1 where there is
  /// none (inside approach, where stress-points sit in the quads between nodes).
  IndexField<MemorySpace> owner;

  StressPointSet() = default;
  explicit StressPointSet(std::size_t n, const std::string& label = "stress_points")
      : position(label + ".position", n),
        velocity(label + ".velocity", n),
        stress(label + ".stress", n),
        plastic_strain(label + ".plastic_strain", n),
        mass(label + ".mass", n),
        density(label + ".density", n),
        owner(Kokkos::view_alloc(label + ".owner", Kokkos::WithoutInitializing), n) {
    Kokkos::deep_copy(owner, -1);
  }

  std::size_t size() const { return position.extent(0); }
};

}  // namespace spsph
