// The fused Standard SPH stage loop (kernels/StandardSphRates.hpp: packed source rows, pairs beyond
// the support skipped) against an O(N^2) brute force written from the unfused pair terms of
// MomentumRate.hpp and VelocityGradient.hpp: every particle against every other, on a jittered
// lattice with random velocities, densities, masses and stresses, a list with a 30 % Verlet skin,
// artificial viscosity, body force and damping; the symmetric form and CSPM's corrected difference
// form with a random correction matrix; with the artificial stress of Eq. (4.82) (std::pow, R from
// core/ArtificialStress.hpp); 1D, 2D and 3D.

#include "TestCommon.hpp"

#include <spsph/core/ArtificialStress.hpp>
#include <spsph/core/Lattice.hpp>
#include <spsph/core/SmoothingKernel.hpp>
#include <spsph/core/StressLayout.hpp>
#include <spsph/kernels/MomentumRate.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/PairKernelCache.hpp>
#include <spsph/kernels/StandardSphRates.hpp>
#include <spsph/kernels/VelocityGradient.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace {

using spsph::Real;
using Exec = Kokkos::DefaultExecutionSpace;
using MS = Exec::memory_space;

template <int Dim>
void check_against_brute_force(bool cspm, Real artificial_stress_epsilon = 0) {
  constexpr int ns = spsph::StressLayout<Dim>::count;
  const int n = Dim == 1 ? 40 : (Dim == 2 ? 12 : 6);
  const Real dx = 0.1;
  spsph::LatticeBlock<Dim> block;
  for (int d = 0; d < Dim; ++d) block.count[d] = n;
  block.spacing = dx;
  block.density = 2000;
  auto nodes = spsph::make_lattice_nodes<Dim, MS>(block);
  spsph::jitter_positions(nodes.position, 0.15 * dx, 5);
  const std::size_t N = nodes.size();
  spsph::ComponentField<ns, MS> stress("stress", N);
  spsph::TensorField<Dim, MS> correction, grad("grad", N);
  spsph::VectorField<Dim, MS> acc("acc", N);
  spsph::test::Random rng(17);
  auto u = Kokkos::create_mirror_view(nodes.velocity);
  auto m = Kokkos::create_mirror_view(nodes.mass);
  auto rho = Kokkos::create_mirror_view(nodes.density);
  auto s = Kokkos::create_mirror_view(stress);
  for (std::size_t i = 0; i < N; ++i) {
    for (int d = 0; d < Dim; ++d) u(i, d) = rng.uniform() - 0.5;
    m(i) = std::pow(dx, Dim) * (1800 + 400 * rng.uniform());
    rho(i) = 1800 + 400 * rng.uniform();
    for (int c = 0; c < ns; ++c) s(i, c) = 1e4 * (rng.uniform() - 0.5);
  }
  Kokkos::deep_copy(nodes.velocity, u);
  Kokkos::deep_copy(nodes.mass, m);
  Kokkos::deep_copy(nodes.density, rho);
  Kokkos::deep_copy(stress, s);
  if (cspm) {
    correction = spsph::TensorField<Dim, MS>("L", N);
    auto L = Kokkos::create_mirror_view(correction);
    for (std::size_t i = 0; i < N; ++i)
      for (int a = 0; a < Dim; ++a)
        for (int b = 0; b < Dim; ++b) L(i, a, b) = Real(a == b) + 0.2 * (rng.uniform() - 0.5);
    Kokkos::deep_copy(correction, L);
  }
  const spsph::CubicSplineKernel<Dim> kernel(1.2 * dx);
  spsph::MomentumParameters<Dim> params;
  params.av_alpha = 0.1;
  params.av_beta = 0.2;
  params.sound_speed = 50;
  params.smoothing_length = kernel.h;
  params.damping = 3;
  for (int d = 0; d < Dim; ++d) params.body_force[d] = -1.5 * (d + 1);
  params.cspm = cspm;

  Exec exec;
  const auto list = spsph::find_neighbours(exec, nodes.position, nodes.position, 1.3 * kernel.support_radius(),
                                           spsph::SelfPairs::Include);
  spsph::PairKernelCache<Dim, MS> pairs;
  spsph::update_pair_kernel_cache(exec, list, nodes.position, nodes.position, kernel, pairs);
  spsph::StandardSphSources<Dim, MS> sources;
  const auto moving = spsph::moving_particles(nodes.velocity, nodes.mass, nodes.density);
  const Real exponent = 2.5;
  spsph::pack_standard_sph_sources(exec, moving, stress, cspm, artificial_stress_epsilon, sources);
  if constexpr (Dim <= 2) {
    if (artificial_stress_epsilon > 0)
      spsph::compute_standard_sph_rates(exec, list, pairs, sources, stress, params, correction,
                                        spsph::node_rates(grad, acc), spsph::NoBoundary<Dim>{},
                                        spsph::make_artificial_stress_pairs<Dim>(kernel, exponent, dx));
    else
      spsph::compute_standard_sph_rates(exec, list, pairs, sources, stress, params, correction,
                                        spsph::node_rates(grad, acc));
  } else {
    spsph::compute_standard_sph_rates(exec, list, pairs, sources, stress, params, correction,
                                      spsph::node_rates(grad, acc));
  }
  exec.fence();
  const auto grad_h = spsph::test::to_host(grad);
  const auto acc_h = spsph::test::to_host(acc);
  const auto x = spsph::test::to_host(nodes.position);
  const auto L = spsph::test::to_host(correction);

  // Brute force: every pair, the unfused terms.
  Real acc_scale = 0, grad_scale = 0, acc_err = 0, grad_err = 0;
  std::size_t pairs_inside = 0;
  for (std::size_t i = 0; i < N; ++i) {
    Real si[Dim][Dim], sj[Dim][Dim], a_ref[Dim] = {}, g_ref[Dim][Dim] = {};
    spsph::load_stress_matrix<Dim>(s, static_cast<int>(i), si);
    for (std::size_t j = 0; j < N; ++j) {
      if (j == i) continue;
      spsph::Vec<Dim> xij, uij, uji;
      Real r2 = 0;
      for (int d = 0; d < Dim; ++d) {
        xij[d] = x(i, d) - x(j, d);
        r2 += xij[d] * xij[d];
        uij[d] = u(i, d) - u(j, d);
        uji[d] = -uij[d];
      }
      if (r2 >= kernel.support_radius() * kernel.support_radius()) continue;
      ++pairs_inside;
      const auto dw = kernel.gradient(xij, std::sqrt(r2));
      const auto dwc = spsph::corrected_gradient<Dim>(dw, L, static_cast<int>(i));
      spsph::accumulate_velocity_gradient_pair<Dim>(m(j) / rho(j), uji, dwc, g_ref);
      spsph::load_stress_matrix<Dim>(s, static_cast<int>(j), sj);
      spsph::accumulate_momentum_pair<Dim>(params, si, sj, rho(i), rho(j), m(j), uij, xij, r2, dw, dwc, a_ref);
      if constexpr (Dim <= 2) {
        if (artificial_stress_epsilon > 0) {  // Eq. (4.82) with std::pow
          Real ri[Dim][Dim], rj[Dim][Dim];
          spsph::artificial_stress<Dim>(si, rho(i), artificial_stress_epsilon, ri);
          spsph::artificial_stress<Dim>(sj, rho(j), artificial_stress_epsilon, rj);
          const Real f = kernel.value(std::sqrt(r2)) / kernel.value(dx);
          for (int a = 0; a < Dim; ++a)
            for (int b = 0; b < Dim; ++b) a_ref[a] += m(j) * std::pow(f, exponent) * (ri[a][b] + rj[a][b]) * dw[b];
        }
      }
    }
    for (int a = 0; a < Dim; ++a) a_ref[a] += params.body_force[a] - params.damping * u(i, a);
    for (int a = 0; a < Dim; ++a) {
      acc_scale = std::max(acc_scale, std::abs(a_ref[a]));
      acc_err = std::max(acc_err, std::abs(acc_h(i, a) - a_ref[a]));
      for (int b = 0; b < Dim; ++b) {
        grad_scale = std::max(grad_scale, std::abs(g_ref[a][b]));
        grad_err = std::max(grad_err, std::abs(grad_h(i, a, b) - g_ref[a][b]));
      }
    }
  }
  EXPECT_GT(pairs_inside, 2 * N) << "too few pairs for a meaningful test";
  EXPECT_GT(list.num_pairs(), pairs_inside + N) << "the skin should add pairs beyond the support";
  ASSERT_GT(acc_scale, 0);
  ASSERT_GT(grad_scale, 0);
  EXPECT_LE(acc_err, 1e-12 * acc_scale) << "acceleration, largest " << acc_scale;
  EXPECT_LE(grad_err, 1e-12 * grad_scale) << "velocity gradient, largest " << grad_scale;
}

TEST(StandardSphRates, SymmetricFormMatchesBruteForce1D) { check_against_brute_force<1>(false); }
TEST(StandardSphRates, SymmetricFormMatchesBruteForce2D) { check_against_brute_force<2>(false); }
TEST(StandardSphRates, SymmetricFormMatchesBruteForce3D) { check_against_brute_force<3>(false); }
TEST(StandardSphRates, CspmDifferenceFormMatchesBruteForce2D) { check_against_brute_force<2>(true); }
TEST(StandardSphRates, WithArtificialStressMatchesBruteForce1D) { check_against_brute_force<1>(false, 0.5); }
TEST(StandardSphRates, WithArtificialStressMatchesBruteForce2D) { check_against_brute_force<2>(false, 0.5); }
TEST(StandardSphRates, CspmDifferenceFormMatchesBruteForce3D) { check_against_brute_force<3>(true); }

TEST(StandardSphRates, SourcesPackedForTheOtherFormAreRefused) {
  spsph::LatticeBlock<2> block;
  block.count[0] = block.count[1] = 4;
  block.spacing = 0.1;
  block.density = 2000;
  auto nodes = spsph::make_lattice_nodes<2, MS>(block);
  spsph::ComponentField<4, MS> stress("stress", nodes.size());
  spsph::TensorField<2, MS> none, grad("grad", nodes.size());
  spsph::VectorField<2, MS> acc("acc", nodes.size());
  const spsph::CubicSplineKernel<2> kernel(0.12);
  Exec exec;
  const auto list = spsph::find_neighbours(exec, nodes.position, nodes.position, kernel.support_radius());
  spsph::PairKernelCache<2, MS> pairs;
  spsph::update_pair_kernel_cache(exec, list, nodes.position, nodes.position, kernel, pairs);
  spsph::StandardSphSources<2, MS> sources;
  spsph::pack_standard_sph_sources(exec, spsph::moving_particles(nodes.velocity, nodes.mass, nodes.density), stress,
                                   true, 0.0, sources);
  spsph::MomentumParameters<2> params;  // symmetric form
  EXPECT_THROW(
      spsph::compute_standard_sph_rates(exec, list, pairs, sources, stress, params, none, spsph::node_rates(grad, acc)),
      std::invalid_argument);
  // CSPM's difference form without its correction matrices (the loop is compiled per form: both
  // or neither) is refused too, and so is a correction with the symmetric form.
  params.cspm = true;
  EXPECT_THROW(
      spsph::compute_standard_sph_rates(exec, list, pairs, sources, stress, params, none, spsph::node_rates(grad, acc)),
      std::invalid_argument);
  spsph::TensorField<2, MS> correction("L", nodes.size());
  spsph::pack_standard_sph_sources(exec, spsph::moving_particles(nodes.velocity, nodes.mass, nodes.density), stress,
                                   false, 0.0, sources);
  params.cspm = false;
  EXPECT_THROW(spsph::compute_standard_sph_rates(exec, list, pairs, sources, stress, params, correction,
                                                 spsph::node_rates(grad, acc)),
               std::invalid_argument);
}

}  // namespace
