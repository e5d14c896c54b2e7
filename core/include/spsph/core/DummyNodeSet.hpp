#pragma once
// Dummy (boundary) nodes behind rigid walls (Section 4.4, Figure 4.6): three layers at dx
// spacing behind the wall, fixed in place. Their velocity and stress are not stored: both depend
// on the interior particle A they interact with, u_B = (1 - beta) u_A + beta u_wall with
// beta = min(beta_max, 1 + d_B / d_A) (Eqs. (4.61)-(4.63)) and sigma_B = sigma_A (4.64), so the
// pair loops evaluate them per pair (kernels/DummyWallTerms.hpp). On a free-slip wall only the
// normal component is mirrored so: u_B = u_A - beta (u_A . n) n.

#include <spsph/core/Types.hpp>

#include <cstddef>
#include <string>

namespace spsph {

template <int Dim, class MemorySpace = DefaultMemorySpace>
struct DummyNodeSet {
  static constexpr int dim = Dim;
  using memory_space = MemorySpace;

  VectorField<Dim, MemorySpace> position;
  ScalarField<MemorySpace> mass;     // rho_0 dx^Dim
  ScalarField<MemorySpace> density;  // rho_0
  /// Distance d_B from the dummy node to the wall surface.
  ScalarField<MemorySpace> wall_distance;
  /// Unit vector from the dummy node towards its nearest wall point (into the material), and 1 for
  /// a free-slip wall (only the normal velocity is mirrored), 0 for no-slip (the default).
  VectorField<Dim, MemorySpace> normal;
  ScalarField<MemorySpace> slip;
  /// When the dummy's wall is removed [s] (DummyWalls::remove_due zeroes its mass then); 0: never.
  ScalarField<MemorySpace> removal_time;

  DummyNodeSet() = default;
  explicit DummyNodeSet(std::size_t n, const std::string& label = "dummy_nodes")
      : position(label + ".position", n),
        mass(label + ".mass", n),
        density(label + ".density", n),
        wall_distance(label + ".wall_distance", n),
        normal(label + ".normal", n),
        slip(label + ".slip", n),
        removal_time(label + ".removal_time", n) {}

  std::size_t size() const { return position.extent(0); }
};

}  // namespace spsph
