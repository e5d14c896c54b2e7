// The fused Standard SPH stage loop (kernels/StandardSphRates.hpp: packed source rows, pairs beyond
// the support skipped) against an O(N^2) brute force written from the unfused pair terms of
// MomentumRate.hpp and VelocityGradient.hpp: every particle against every other, on a jittered
// lattice with random velocities, densities, masses and stresses, a list with a 30 % Verlet skin,
// artificial viscosity, body force and damping; the symmetric form and CSPM's corrected difference
// form with a random correction matrix; with the artificial stress of Eq. (4.82) (std::pow, R from
// core/ArtificialStress.hpp); 1D, 2D and 3D. The pair gradients evaluated in place
// (KernelPairGradients) and those of the sliced cache (SlicedPairCache, read 8 or 4 targets at a time
// where the build has SIMD lanes) must give bitwise the rates of the cached ones.

#include "TestCommon.hpp"

#include <spsph/core/ArtificialStress.hpp>
#include <spsph/core/LaneSimd.hpp>
#include <spsph/core/Lattice.hpp>
#include <spsph/core/SmoothingKernel.hpp>
#include <spsph/core/StressLayout.hpp>
#include <spsph/core/materials/DruckerPrager.hpp>
#include <spsph/kernels/MomentumRate.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/PairGradients.hpp>
#include <spsph/kernels/PairKernelCache.hpp>
#include <spsph/kernels/SlicedPairCache.hpp>
#include <spsph/kernels/StandardSphRates.hpp>
#include <spsph/kernels/StressRate.hpp>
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
  block.count[Dim - 1] = n - 1;  // 39, 132 and 180 nodes: the last group of 8 targets is partly empty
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
  const auto compute = [&](const auto& pair_source, const spsph::TensorField<Dim, MS>& g,
                           const spsph::VectorField<Dim, MS>& a) {
    if constexpr (Dim <= 2) {
      if (artificial_stress_epsilon > 0) {
        spsph::compute_standard_sph_rates(exec, list, pair_source, sources, stress, params, correction,
                                          spsph::node_rates(g, a), spsph::NoBoundary<Dim>{},
                                          spsph::make_artificial_stress_pairs<Dim>(kernel, exponent, dx));
        return;
      }
    }
    spsph::compute_standard_sph_rates(exec, list, pair_source, sources, stress, params, correction,
                                      spsph::node_rates(g, a));
  };
  compute(pairs, grad, acc);
  // The in-place pair gradients (no cache) give bitwise the same rates.
  spsph::TensorField<Dim, MS> grad_in_place("grad_in_place", N);
  spsph::VectorField<Dim, MS> acc_in_place("acc_in_place", N);
  compute(spsph::KernelPairGradients<Dim, MS, spsph::CubicSplineKernel<Dim>>(nodes.position, nodes.position, kernel),
          grad_in_place, acc_in_place);
  // So does the sliced cache (8 targets side by side, the pairs with grad W != 0 only), read by
  // the loop over 8 targets at once where this build has it (SPSPH_LANE_SIMD), else by the scalar loop.
  // With the artificial stress the loop over 8 targets reads f_ij from the cache's W_ij: a cache
  // filled without them is refused there.
  spsph::SlicedPairCache<Dim, MS> sliced;
  spsph::TensorField<Dim, MS> grad_sliced("grad_sliced", N);
  spsph::VectorField<Dim, MS> acc_sliced("acc_sliced", N);
  if (SPSPH_LANE_SIMD && artificial_stress_epsilon > 0) {
    spsph::update_sliced_pair_cache(exec, list, nodes.position, nodes.position, kernel, sliced);
    EXPECT_THROW(compute(sliced, grad_sliced, acc_sliced), std::invalid_argument);
  }
  spsph::update_sliced_pair_cache(exec, list, nodes.position, nodes.position, kernel, sliced,
                                  artificial_stress_epsilon > 0);
  compute(sliced, grad_sliced, acc_sliced);
  exec.fence();
  const auto count_differences = [&](const spsph::TensorField<Dim, MS>& g_other,
                                     const spsph::VectorField<Dim, MS>& a_other) {
    const auto g1 = spsph::test::to_host(grad), g2 = spsph::test::to_host(g_other);
    const auto a1 = spsph::test::to_host(acc), a2 = spsph::test::to_host(a_other);
    std::size_t differ = 0;
    for (std::size_t i = 0; i < N; ++i)
      for (int a = 0; a < Dim; ++a) {
        differ += a1(i, a) != a2(i, a) || std::signbit(a1(i, a)) != std::signbit(a2(i, a));
        for (int b = 0; b < Dim; ++b)
          differ += g1(i, a, b) != g2(i, a, b) || std::signbit(g1(i, a, b)) != std::signbit(g2(i, a, b));
      }
    return differ;
  };
  EXPECT_EQ(count_differences(grad_in_place, acc_in_place), 0u)
      << "in-place pair gradients differ from the cached ones";
  EXPECT_EQ(count_differences(grad_sliced, acc_sliced), 0u)
      << "the sliced cache's rates differ from the list-ordered cache's (lanes: " << SPSPH_LANE_SIMD << ")";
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

// The stress rates computed in the stage loop (ParticleStressRates) are bitwise those of the
// separate compute_stress_rate pass over the gradient the loop wrote: a Drucker-Prager soil with
// random stresses, a third of them on the yield cone, and random velocities (plastic loading and
// unloading both occur).
TEST(StandardSphRates, StressRatesInTheLoopAreBitwiseTheSeparatePass) {
  constexpr int D = 2, ns = spsph::StressLayout<D>::count;
  const Real dx = 0.1;
  spsph::LatticeBlock<D> block;
  block.count[0] = block.count[1] = 10;
  block.spacing = dx;
  block.density = 2000;
  auto nodes = spsph::make_lattice_nodes<D, MS>(block);
  spsph::jitter_positions(nodes.position, 0.15 * dx, 3);
  spsph::jitter_positions(nodes.velocity, 0.5, 4);
  const std::size_t N = nodes.size();
  spsph::DruckerPrager soil;
  soil.elastic.young_modulus = 1.8e6;
  soil.elastic.poisson_ratio = 0.3;
  soil.cohesion = 5e3;
  soil.friction_angle = 25 * M_PI / 180;
  soil.prepare();
  spsph::ComponentField<ns, MS> stress("stress", N);
  spsph::ScalarField<MS> plastic("plastic", N);
  {
    spsph::test::Random rng(23);
    auto s = Kokkos::create_mirror_view(stress);
    for (std::size_t i = 0; i < N; ++i) {
      spsph::SymTensor t;
      t.xx = -2e4 * rng.uniform(), t.yy = -2e4 * rng.uniform(), t.zz = -2e4 * rng.uniform();
      t.xy = 2e4 * (rng.uniform() - 0.5);
      if (i % 3 == 0) t = soil.return_to_yield_surface(spsph::SymTensor(t) * 4.0, 0, 0);  // on the cone
      spsph::store_stress<D>(s, static_cast<int>(i), t);
    }
    Kokkos::deep_copy(stress, s);
  }
  const spsph::CubicSplineKernel<D> kernel(1.2 * dx);
  spsph::MomentumParameters<D> params;
  params.av_alpha = params.av_beta = 0.1;
  params.sound_speed = 30;
  params.smoothing_length = kernel.h;
  Exec exec;
  const auto list = spsph::find_neighbours(exec, nodes.position, nodes.position, 1.1 * kernel.support_radius());
  spsph::PairKernelCache<D, MS> pairs;
  spsph::update_pair_kernel_cache(exec, list, nodes.position, nodes.position, kernel, pairs);
  spsph::StandardSphSources<D, MS> sources;
  spsph::pack_standard_sph_sources(exec, spsph::moving_particles(nodes.velocity, nodes.mass, nodes.density), stress,
                                   false, 0.0, sources);
  spsph::TensorField<D, MS> none, grad("grad", N);
  spsph::VectorField<D, MS> acc("acc", N);
  struct Rates {
    spsph::ComponentField<ns, MS> stress;
    spsph::ScalarField<MS> plastic, density;
  };
  const auto make = [&](const char* label) {
    return Rates{spsph::ComponentField<ns, MS>(std::string(label) + ".stress", N),
                 spsph::ScalarField<MS>(std::string(label) + ".plastic", N),
                 spsph::ScalarField<MS>(std::string(label) + ".density", N)};
  };
  const Rates separate = make("separate"), fused = make("fused");
  const Real time = 0.25;
  spsph::compute_standard_sph_rates(exec, list, pairs, sources, stress, params, none, spsph::node_rates(grad, acc));
  spsph::compute_stress_rate(exec, grad, stress, plastic, nodes.density, soil, time, separate.stress, separate.plastic,
                             separate.density);
  // As the phase calls it: on the sliced cache, the acceleration only, the gradient not stored.
  spsph::SlicedPairCache<D, MS> sliced;
  spsph::update_sliced_pair_cache(exec, list, nodes.position, nodes.position, kernel, sliced);
  spsph::VectorField<D, MS> acc_fused("acc_fused", N);
  spsph::compute_standard_sph_rates(exec, list, sliced, sources, stress, params, none, spsph::node_rates(acc_fused),
                                    spsph::NoBoundary<D>{}, spsph::NoArtificialStressPairs{},
                                    spsph::particle_stress_rates<MS, D>(stress, plastic, nodes.density, soil, time,
                                                                        fused.stress, fused.plastic, fused.density));
  exec.fence();
  const auto s1 = spsph::test::to_host(separate.stress), s2 = spsph::test::to_host(fused.stress);
  const auto p1 = spsph::test::to_host(separate.plastic), p2 = spsph::test::to_host(fused.plastic);
  const auto d1 = spsph::test::to_host(separate.density), d2 = spsph::test::to_host(fused.density);
  const auto a1 = spsph::test::to_host(acc), a2 = spsph::test::to_host(acc_fused);
  std::size_t differ = 0, plastic_nodes = 0;
  Real largest = 0;
  for (std::size_t i = 0; i < N; ++i) {
    for (int d = 0; d < D; ++d) differ += a1(i, d) != a2(i, d);
    for (int c = 0; c < ns; ++c) {
      differ += s1(i, c) != s2(i, c);
      largest = std::max(largest, std::abs(s1(i, c)));
    }
    differ += (p1(i) != p2(i)) + (d1(i) != d2(i));
    plastic_nodes += p1(i) > 0;
  }
  EXPECT_EQ(differ, 0u);
  EXPECT_GT(plastic_nodes, N / 10) << "too few nodes loading plastically for the test to mean anything";
  EXPECT_TRUE(std::isfinite(largest) && largest > 0);
}

}  // namespace
