#pragma once
// Conditions imposed directly on boundary nodes (small-displacement cases, Section 5.3): fixed
// velocity components, zero stress components (zero traction on a face: sigma_nn, sigma_nt = 0;
// symmetry: zero normal velocity and zero shear stress). Applied to the state after every RK4
// stage update, at that state's time: a fixed velocity may end at fixed_velocity_until(i), after
// which the node's fixed components are held at zero (a load removed, Section 5.4's free-sides
// variant).

#include <spsph/core/StressLayout.hpp>
#include <spsph/core/Types.hpp>

#include <cstdint>
#include <limits>

namespace spsph {

template <int Dim, class MemorySpace>
struct NodeConstraints {
  FlagField<MemorySpace> fixed_velocity_mask;  // bit d: u_d is held at fixed_velocity(i, d)
  VectorField<Dim, MemorySpace> fixed_velocity;
  ScalarField<MemorySpace> fixed_velocity_until;  // [s]; +inf: for the whole run
  FlagField<MemorySpace> zero_stress_mask;        // bit c: stress component c (StressLayout order) is zero
  bool any = false;

  NodeConstraints() = default;
  explicit NodeConstraints(std::size_t n)
      : fixed_velocity_mask("constraints.fixed_velocity_mask", n),
        fixed_velocity("constraints.fixed_velocity", n),
        fixed_velocity_until("constraints.fixed_velocity_until", n),
        zero_stress_mask("constraints.zero_stress_mask", n) {
    Kokkos::deep_copy(fixed_velocity_until, std::numeric_limits<Real>::infinity());
  }
};

/// Stress component index (StressLayout<Dim>) of sigma_ab.
template <int Dim>
constexpr int stress_component(int a, int b) {
  if (a > b) return stress_component<Dim>(b, a);
  if (a == b) return a == 0 ? StressLayout<Dim>::xx : (a == 1 ? StressLayout<Dim>::yy : StressLayout<Dim>::zz);
  if constexpr (Dim == 2) return StressLayout<2>::xy;
  if constexpr (Dim == 3) return a == 0 ? (b == 1 ? StressLayout<3>::xy : StressLayout<3>::xz) : StressLayout<3>::yz;
  return -1;
}

/// Node i's zero-stress components set to zero (the stress part of the constraints).
template <int Dim, class MemorySpace, class StressView>
KOKKOS_INLINE_FUNCTION void zero_constrained_stress(const NodeConstraints<Dim, MemorySpace>& constraints,
                                                    const StressView& stress, int i, int ncomp) {
  const std::uint32_t smask = constraints.zero_stress_mask(i);
  for (int c = 0; c < ncomp; ++c)
    if (smask & (1u << c)) stress(i, c) = 0;
}

/// The constraints of node i on the state (velocity, stress) at `time`: what apply_node_constraints
/// does per node, for a stage update that handles node i in one go (StandardSphPhase).
template <int Dim, class MemorySpace, class StressView>
KOKKOS_INLINE_FUNCTION void constrain_node(const NodeConstraints<Dim, MemorySpace>& constraints,
                                           const VectorField<Dim, MemorySpace>& velocity, const StressView& stress,
                                           int i, int ncomp, Real time) {
  const std::uint32_t vmask = constraints.fixed_velocity_mask(i);
  const bool held = time <= constraints.fixed_velocity_until(i);
  for (int d = 0; d < Dim; ++d)
    if (vmask & (1u << d)) velocity(i, d) = held ? constraints.fixed_velocity(i, d) : Real(0);
  zero_constrained_stress(constraints, stress, i, ncomp);
}

template <class ExecSpace, int Dim, class MemorySpace, class StressView>
void apply_node_constraints(const ExecSpace& exec, const NodeConstraints<Dim, MemorySpace>& constraints,
                            const VectorField<Dim, MemorySpace>& velocity, const StressView& stress, Real time) {
  if (!constraints.any) return;
  const int ncomp = static_cast<int>(stress.extent(1));
  Kokkos::parallel_for(
      "spsph::node_constraints", Kokkos::RangePolicy<ExecSpace>(exec, 0, velocity.extent(0)),
      KOKKOS_LAMBDA(const int i) { constrain_node(constraints, velocity, stress, i, ncomp, time); });
}

/// The zero-stress part of apply_node_constraints alone: for a stress interpolated again onto the
/// nodes of a state whose velocities are already constrained (output refreshes).
template <class ExecSpace, int Dim, class MemorySpace, class StressView>
void apply_zero_stress_constraints(const ExecSpace& exec, const NodeConstraints<Dim, MemorySpace>& constraints,
                                   const StressView& stress) {
  if (!constraints.any) return;
  const int ncomp = static_cast<int>(stress.extent(1));
  Kokkos::parallel_for(
      "spsph::zero_stress_constraints", Kokkos::RangePolicy<ExecSpace>(exec, 0, stress.extent(0)),
      KOKKOS_LAMBDA(const int i) { zero_constrained_stress(constraints, stress, i, ncomp); });
}

}  // namespace spsph
