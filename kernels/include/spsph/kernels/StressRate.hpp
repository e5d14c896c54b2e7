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

template <class ExecSpace, int Dim, class MemorySpace, class Material, class StressView>
void compute_stress_rate(const ExecSpace& exec, const TensorField<Dim, MemorySpace>& velocity_gradient,
                         const StressView& stress, const ScalarField<MemorySpace>& plastic_strain,
                         const ScalarField<MemorySpace>& density, const Material& material, Real time,
                         const StressView& stress_rate, const ScalarField<MemorySpace>& plastic_strain_rate,
                         const ScalarField<MemorySpace>& density_rate) {
  Kokkos::parallel_for(
      "spsph::stress_rate", Kokkos::RangePolicy<ExecSpace>(exec, 0, stress.extent(0)), KOKKOS_LAMBDA(const int i) {
        Real grad[Dim][Dim];
        Real divergence = 0;
        for (int a = 0; a < Dim; ++a) {
          for (int b = 0; b < Dim; ++b) grad[a][b] = velocity_gradient(i, a, b);
          divergence += grad[a][a];
        }
        Real eps_p_rate = 0;
        const SymTensor rate =
            constitutive_rate<Dim>(material, load_stress<Dim>(stress, i), grad, plastic_strain(i), time, eps_p_rate);
        store_stress<Dim>(stress_rate, i, rate);
        plastic_strain_rate(i) = eps_p_rate;
        density_rate(i) = -density(i) * divergence;
      });
}

/// Applies the material's stress correction (Drucker-Prager return to the yield surface, Section
/// 4.3.1) to every particle; a no-op for models without one.
template <class ExecSpace, int Dim, class MemorySpace, class Material, class StressView>
void return_stresses_to_yield_surface(const ExecSpace& exec, const StressView& stress,
                                      const ScalarField<MemorySpace>& plastic_strain, const Material& material,
                                      Real time) {
  if constexpr (Dim == 1) return;  // 1D bars are elastic
  Kokkos::parallel_for(
      "spsph::stress_return", Kokkos::RangePolicy<ExecSpace>(exec, 0, stress.extent(0)), KOKKOS_LAMBDA(const int i) {
        const SymTensor s = load_stress<Dim>(stress, i);
        store_stress<Dim>(stress, i, material.return_to_yield_surface(s, plastic_strain(i), time));
      });
}

}  // namespace spsph
