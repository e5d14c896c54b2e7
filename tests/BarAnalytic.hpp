#pragma once
// d'Alembert solution of the 1D elastic bar of Section 5.2 (Dyka et al. 1995/1997 set-up): a bar of
// length L with free ends, the left quarter moving at v0 and the rest at rest, zero initial stress.
// With V the even, 2L-periodic extension of the initial velocity (free ends reflect stress with a
// sign change, velocity without):
//   v(x, t) = [V(x - ct) + V(x + ct)] / 2,   sigma(x, t) = rho c [V(x + ct) - V(x - ct)] / 2.

#include <spsph/core/Lattice.hpp>

#include <cmath>

namespace spsph::test {

constexpr double dyka_bar_length = 0.1333;  // [m], steel: E = 200 GPa, rho = 7833 kg/m^3

/// The bar's n nodes (node-centred lattice over [0, L]) with the left quarter at -5 m/s.
template <class MemorySpace>
NodeSet<1, MemorySpace> dyka_bar_nodes(int n) {
  LatticeBlock<1> block;
  block.count = {n};
  block.spacing = dyka_bar_length / (n - 1);
  block.density = 7833;
  auto nodes = make_lattice_nodes<1, MemorySpace>(block);
  auto u = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), nodes.velocity);
  auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), nodes.position);
  for (int i = 0; i < n; ++i) u(i, 0) = x(i, 0) <= dyka_bar_length / 4 + 1e-12 ? -5.0 : 0.0;
  Kokkos::deep_copy(nodes.velocity, u);
  return nodes;
}

struct BarAnalytic {
  double length, v0, rho, c;

  double initial_velocity_extension(double x) const {
    double y = std::fmod(x, 2 * length);
    if (y < 0) y += 2 * length;
    if (y > length) y = 2 * length - y;  // even extension about x = L
    return y < length / 4 ? v0 : 0.0;
  }
  double velocity(double x, double t) const {
    return 0.5 * (initial_velocity_extension(x - c * t) + initial_velocity_extension(x + c * t));
  }
  double stress(double x, double t) const {
    return 0.5 * rho * c * (initial_velocity_extension(x + c * t) - initial_velocity_extension(x - c * t));
  }
};

}  // namespace spsph::test
