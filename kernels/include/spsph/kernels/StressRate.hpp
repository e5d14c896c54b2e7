#pragma once
// Rate of stress at each stress-carrying particle (the F_2 of Eq. (4.106)): the Jaumann term (4.39)
// plus the material's D^e : eps_dot - g^{eps_p} (Eqs. (3.56), (4.48)), from the velocity gradient
// already computed there. Also returns the equivalent plastic strain rate, and the density rate of
// the continuity equation rho_dot = -rho div u (Eq. (4.29), with div u the trace of the gradient).

#include <spsph/core/JaumannRate.hpp>
#include <spsph/core/SymTensor.hpp>
#include <spsph/core/Types.hpp>

namespace spsph {

/// Stress rate at one particle. (A separate function, not inline in the kernel below: CUDA lambdas
/// may not first-capture variables inside `if constexpr`.)
template <int Dim, class Material>
KOKKOS_INLINE_FUNCTION SymTensor constitutive_rate(const Material& material, const SymTensor& s,
                                                   const Real (&grad)[Dim][Dim], Real plastic_strain, Real time,
                                                   Real& plastic_strain_rate) {
  plastic_strain_rate = 0;
  if constexpr (Dim == 1) {
    // 1D bar: uniaxial stress, sigma_xx_dot = E eps_xx_dot (no rotation in 1D).
    SymTensor rate;
    rate.xx = material.uniaxial_stress_rate(grad[0][0]);
    return rate;
  } else {
    const SymTensor eps_rate = strain_rate_from_gradient<Dim>(grad);
    return jaumann_rate<Dim>(s, grad) + material.stress_rate(eps_rate, s, plastic_strain, time, plastic_strain_rate);
  }
}

/// The rates of one particle i from its velocity gradient: the stress rate (Jaumann + material),
/// the equivalent plastic strain rate and the continuity density rate. compute_stress_rate runs
/// it over every particle; a pair loop that has the gradient at hand (the Standard SPH stage
/// loop, StandardSphRates.hpp) runs it per target instead of a separate pass.
template <int Dim, class MemorySpace, class Material, class StressView>
struct ParticleStressRates {
  static constexpr bool active = true;
  StressView stress;
  ScalarField<MemorySpace> plastic_strain, density;
  Material material;
  Real time = 0;
  StressView stress_rate;
  ScalarField<MemorySpace> plastic_strain_rate, density_rate;

  KOKKOS_INLINE_FUNCTION void operator()(int i, const Real (&grad)[Dim][Dim]) const {
    Real divergence = 0;
    for (int a = 0; a < Dim; ++a) divergence += grad[a][a];
    Real eps_p_rate = 0;
    const SymTensor rate =
        constitutive_rate<Dim>(material, load_stress<Dim>(stress, i), grad, plastic_strain(i), time, eps_p_rate);
    store_stress<Dim>(stress_rate, i, rate);
    plastic_strain_rate(i) = eps_p_rate;
    density_rate(i) = -density(i) * divergence;
  }
};

/// For loops without the per-particle rates.
struct NoParticleStressRates {
  static constexpr bool active = false;
  template <int Dim>
  KOKKOS_INLINE_FUNCTION void operator()(int, const Real (&)[Dim][Dim]) const {}
};

template <class MemorySpace, int Dim, class Material, class StressView>
ParticleStressRates<Dim, MemorySpace, Material, StressView> particle_stress_rates(
    const StressView& stress, const ScalarField<MemorySpace>& plastic_strain, const ScalarField<MemorySpace>& density,
    const Material& material, Real time, const StressView& stress_rate,
    const ScalarField<MemorySpace>& plastic_strain_rate, const ScalarField<MemorySpace>& density_rate) {
  return {stress, plastic_strain, density, material, time, stress_rate, plastic_strain_rate, density_rate};
}

template <class ExecSpace, int Dim, class MemorySpace, class Material, class StressView>
void compute_stress_rate(const ExecSpace& exec, const TensorField<Dim, MemorySpace>& velocity_gradient,
                         const StressView& stress, const ScalarField<MemorySpace>& plastic_strain,
                         const ScalarField<MemorySpace>& density, const Material& material, Real time,
                         const StressView& stress_rate, const ScalarField<MemorySpace>& plastic_strain_rate,
                         const ScalarField<MemorySpace>& density_rate) {
  const ParticleStressRates<Dim, MemorySpace, Material, StressView> rates{
      stress, plastic_strain, density, material, time, stress_rate, plastic_strain_rate, density_rate};
  Kokkos::parallel_for(
      "spsph::stress_rate", Kokkos::RangePolicy<ExecSpace>(exec, 0, stress.extent(0)), KOKKOS_LAMBDA(const int i) {
        Real grad[Dim][Dim];
        for (int a = 0; a < Dim; ++a)
          for (int b = 0; b < Dim; ++b) grad[a][b] = velocity_gradient(i, a, b);
        rates(i, grad);
      });
}

/// The material's stress correction of particle i (Drucker-Prager's return to the yield surface,
/// Section 4.3.1; nothing for models without one, and nothing in 1D, whose bars are elastic).
template <int Dim, class Material, class StressView, class PlasticView>
KOKKOS_INLINE_FUNCTION void return_stress_to_yield_surface(const Material& material, const StressView& stress,
                                                           const PlasticView& plastic_strain, int i, Real time) {
  if constexpr (Dim > 1) {
    const SymTensor s = load_stress<Dim>(stress, i);
    store_stress<Dim>(stress, i, material.return_to_yield_surface(s, plastic_strain(i), time));
  } else {
    (void)material, (void)stress, (void)plastic_strain, (void)i, (void)time;
  }
}

/// Applies the material's stress correction to every particle (return_stress_to_yield_surface).
template <class ExecSpace, int Dim, class MemorySpace, class Material, class StressView>
void return_stresses_to_yield_surface(const ExecSpace& exec, const StressView& stress,
                                      const ScalarField<MemorySpace>& plastic_strain, const Material& material,
                                      Real time) {
  if constexpr (Dim == 1) return;  // 1D bars are elastic
  Kokkos::parallel_for(
      "spsph::stress_return", Kokkos::RangePolicy<ExecSpace>(exec, 0, stress.extent(0)),
      KOKKOS_LAMBDA(const int i) { return_stress_to_yield_surface<Dim>(material, stress, plastic_strain, i, time); });
}

}  // namespace spsph
