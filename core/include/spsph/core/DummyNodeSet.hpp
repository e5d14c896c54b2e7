#pragma once
// Dummy (boundary) nodes behind solid walls (Section 4.5.1): fixed positions, with velocity and
// stress assigned each stage from the nearest material particle so that the wall acts no-slip.

#include <spsph/core/StressLayout.hpp>
#include <spsph/core/Types.hpp>

#include <cstddef>
#include <string>

namespace spsph {

template <int Dim, class MemorySpace = DefaultMemorySpace>
struct DummyNodeSet {
  static constexpr int dim = Dim;
  using memory_space = MemorySpace;

  VectorField<Dim, MemorySpace> position;
  VectorField<Dim, MemorySpace> velocity;
  ComponentField<StressLayout<Dim>::count, MemorySpace> stress;
  ScalarField<MemorySpace> mass;
  ScalarField<MemorySpace> density;
  /// Distance d_B from the dummy node to the wall, used in the velocity extrapolation
  /// u_B = (1 - beta) u_A + beta u_wall, beta = min(beta_max, 1 + d_B / d_A).
  ScalarField<MemorySpace> wall_distance;

  DummyNodeSet() = default;
  explicit DummyNodeSet(std::size_t n, const std::string& label = "dummy_nodes")
      : position(label + ".position", n),
        velocity(label + ".velocity", n),
        stress(label + ".stress", n),
        mass(label + ".mass", n),
        density(label + ".density", n),
        wall_distance(label + ".wall_distance", n) {}

  std::size_t size() const { return position.extent(0); }
};

}  // namespace spsph
