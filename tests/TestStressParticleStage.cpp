// The fused stage loops of Stress-Particle SPH (StressParticleStage.hpp) against the separate kernels
// they replace. On a 12 x 12 lattice (dx = 0.1, h = 1.2 dx) with SP2 or IIB stress-points, random
// node velocities and random stress-point stresses and plastic strains, the reference path is
//
//   Shepard interpolation node -> stress-point velocity and stress-point -> node stress
//   (ShepardInterpolation.hpp via interpolate), apply_node_constraints on the node stress (zero-stress
//   bits on three faces), compute_stress_particle_node_rates (with the node CSPM correction of
//   compute_cspm_correction when the divergence is corrected), compute_velocity_gradient (with the
//   stress-point CSPM correction when the gradient is corrected), compute_stress_rate;
//
// and stress_particle_node_stage + stress_particle_point_stage over make_transfer_pair_cache caches
// must give the same node stress, node accelerations, stress-point velocities, stress rates and
// plastic-strain rates to round-off, for LinearElastic and DruckerPrager, without CSPM, with CSPM on
// the divergence, on the velocity gradient or both, with artificial viscosity + gravity + damping,
// and without constraints.

#include "TestCommon.hpp"
#include "reference/DirectInterpolation.hpp"
#include "reference/StressParticleReferenceRates.hpp"
#include "reference/UnfusedVelocityGradient.hpp"

#include <spsph/core/Lattice.hpp>
#include <spsph/core/Math.hpp>
#include <spsph/core/SmoothingKernel.hpp>
#include <spsph/core/StressPointLayout.hpp>
#include <spsph/core/materials/DruckerPrager.hpp>
#include <spsph/core/materials/LinearElastic.hpp>
#include <spsph/kernels/CspmCorrection.hpp>
#include <spsph/kernels/InterpolationWeights.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/NodeConstraints.hpp>
#include <spsph/kernels/StressParticleStage.hpp>
#include <spsph/kernels/StressRate.hpp>
#include <spsph/kernels/VelocityGradient.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace {

using spsph::Real;

using StageBackends = spsph::test::BackendsInDims<2>;

struct StageCase {
  std::string name;
  bool cspm_divergence = false;
  bool cspm_velocity_gradient = false;
  Real av_alpha = 0, av_beta = 0;  // with AV on, also gravity and damping
  bool constrained = true;
};

std::vector<StageCase> stage_cases() {
  return {
      {"no CSPM", false, false, 0, 0, true},
      {"CSPM divergence", true, false, 0, 0, true},
      {"CSPM velocity gradient", false, true, 0, 0, true},
      {"CSPM both", true, true, 0, 0, true},
      {"AV + gravity + damping", false, false, 0.1, 0, true},
      {"AV (alpha, beta) + gravity + damping + CSPM both", true, true, 0.1, 0.2, true},
      {"no constraints", false, false, 0, 0, false},
  };
}

/// Every value of a device field, on the host, row by row.
template <class V>
std::vector<Real> flatten(const V& v) {
  const auto h = spsph::test::to_host(v);
  std::vector<Real> out;
  if constexpr (V::rank == 1) {
    for (std::size_t i = 0; i < h.extent(0); ++i) out.push_back(h(i));
  } else {
    for (std::size_t i = 0; i < h.extent(0); ++i)
      for (std::size_t c = 0; c < h.extent(1); ++c) out.push_back(h(i, c));
  }
  return out;
}

/// max |got - ref| / max |ref| (the absolute difference where ref is zero throughout).
Real relative_difference(const std::vector<Real>& got, const std::vector<Real>& ref) {
  EXPECT_EQ(got.size(), ref.size());
  Real scale = 0, diff = 0;
  for (std::size_t k = 0; k < std::min(got.size(), ref.size()); ++k) {
    scale = std::max(scale, std::abs(ref[k]));
    diff = std::max(diff, std::abs(got[k] - ref[k]));
    EXPECT_TRUE(std::isfinite(got[k])) << "entry " << k;
  }
  return scale > 0 ? diff / scale : diff;
}

struct StageResult {
  std::vector<Real> node_stress, acceleration, sp_velocity, stress_rate, plastic_rate;
};

spsph::LinearElastic elastic_material() {
  spsph::LinearElastic m;
  m.young_modulus = 8e7;
  m.poisson_ratio = 0.3;
  return m;
}

spsph::DruckerPrager drucker_prager_material() {
  spsph::DruckerPrager m;
  m.elastic = elastic_material();
  m.cohesion = 5e3;
  m.friction_angle = 20.0 * spsph::math::pi / 180.0;
  m.dilatancy_angle = 0;
  return m;
}

template <class B>
class StressParticleStageTest : public ::testing::Test {
 protected:
  static constexpr int D = B::dim;
  using MS = typename B::memory_space;
  using Exec = typename B::exec_space;
  using Stress = spsph::ComponentField<spsph::StressLayout<D>::count, MS>;
  using Kernel = spsph::CubicSplineKernel<D>;
  static constexpr int ncomp = spsph::StressLayout<D>::count;

  static constexpr Real dx = 0.1;
  static constexpr Real rho0 = 2000;
  static constexpr Real h = 1.2 * dx;
  static constexpr Real stage_time = 0.37;

  struct Setup {
    std::string name;
    spsph::NodeSet<D, MS> nodes;
    spsph::StressPointSet<D, MS> points;
    spsph::NeighbourList<MS> node_to_points, point_to_nodes, node_to_nodes;
    spsph::NodeConstraints<D, MS> constraints;
    spsph::TensorField<D, MS> node_cspm, point_cspm;
    std::vector<std::uint32_t> zero_stress_mask;  // host copy
  };

  static Setup make_setup(bool inside) {
    spsph::LatticeBlock<D> block;
    block.count = {11, 11};  // 121 nodes: the last pass of 8 (or 4) nodes has a single one
    block.spacing = dx;
    block.density = rho0;
    Setup s;
    s.name = inside ? "SP2" : "IIB";
    s.nodes = spsph::make_lattice_nodes<D, MS>(block);
    s.points = inside ? spsph::make_inside_stress_points<D, MS>(block, spsph::InsideConfiguration::SP2)
                      : spsph::make_outside_stress_points<D, MS>(s.nodes, dx, spsph::OutsideConfiguration::IIB);
    const std::size_t n = s.nodes.size(), m = s.points.size();
    spsph::test::Random rng(inside ? 11 : 12);
    {
      auto u = Kokkos::create_mirror_view(s.nodes.velocity);
      for (std::size_t i = 0; i < n; ++i)
        for (int d = 0; d < D; ++d) u(i, d) = 2 * rng.uniform() - 1;
      Kokkos::deep_copy(s.nodes.velocity, u);
    }
    {
      // Compressive mean stress with deviators large enough that some stress-points lie beyond
      // the Drucker-Prager cone (so that both branches of its rate are exercised).
      using L = spsph::StressLayout<D>;
      auto sigma = Kokkos::create_mirror_view(s.points.stress);
      auto eps = Kokkos::create_mirror_view(s.points.plastic_strain);
      for (std::size_t j = 0; j < m; ++j) {
        sigma(j, L::xx) = -2e4 + 1.5e4 * (2 * rng.uniform() - 1);
        sigma(j, L::yy) = -2e4 + 1.5e4 * (2 * rng.uniform() - 1);
        sigma(j, L::zz) = -2e4 + 1.5e4 * (2 * rng.uniform() - 1);
        sigma(j, L::xy) = 1e4 * (2 * rng.uniform() - 1);
        eps(j) = 1e-3 * rng.uniform();
      }
      Kokkos::deep_copy(s.points.stress, sigma);
      Kokkos::deep_copy(s.points.plastic_strain, eps);
    }
    const Kernel kernel(h);
    const Real radius = kernel.support_radius();
    s.node_to_points = spsph::find_neighbours(Exec(), s.nodes.position, s.points.position, radius);
    s.point_to_nodes = spsph::find_neighbours(Exec(), s.points.position, s.nodes.position, radius);
    s.node_to_nodes = spsph::find_neighbours(Exec(), s.nodes.position, s.nodes.position, radius);
    // Zero-stress bits: traction-free top (yy, xy) and right (xx, xy) faces, symmetry on the left
    // face (xy); the bottom face is left free of constraints.
    s.constraints = spsph::NodeConstraints<D, MS>(n);
    s.constraints.any = true;
    {
      using L = spsph::StressLayout<D>;
      const auto flags = spsph::test::to_host(s.nodes.flags);
      auto mask = Kokkos::create_mirror_view(s.constraints.zero_stress_mask);
      s.zero_stress_mask.assign(n, 0u);
      for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t bits = 0;
        if (flags(i) & spsph::node_flags::face_max(1)) bits |= (1u << L::yy) | (1u << L::xy);
        if (flags(i) & spsph::node_flags::face_max(0)) bits |= (1u << L::xx) | (1u << L::xy);
        if (flags(i) & spsph::node_flags::face_min(0)) bits |= 1u << L::xy;
        mask(i) = bits;
        s.zero_stress_mask[i] = bits;
      }
      Kokkos::deep_copy(s.constraints.zero_stress_mask, mask);
    }
    s.node_cspm = spsph::TensorField<D, MS>("node_cspm", n);
    spsph::compute_cspm_correction(Exec(), s.node_to_points, s.nodes.position, s.points.position, s.points.mass,
                                   s.points.density, kernel, s.node_cspm);
    s.point_cspm = spsph::TensorField<D, MS>("point_cspm", m);
    spsph::compute_cspm_correction(Exec(), s.point_to_nodes, s.points.position, s.nodes.position, s.nodes.mass,
                                   s.nodes.density, kernel, s.point_cspm);
    Kokkos::fence();
    return s;
  }

  template <class Material>
  static spsph::MomentumParameters<D> parameters(const StageCase& c, const Material& material) {
    spsph::MomentumParameters<D> p;
    p.cspm = c.cspm_divergence;
    if (c.av_alpha > 0 || c.av_beta > 0) {
      p.av_alpha = c.av_alpha;
      p.av_beta = c.av_beta;
      p.sound_speed = material.sound_speed(rho0);
      p.smoothing_length = h;
      p.body_force[0] = 0;
      p.body_force[1] = -9.81;
      p.damping = 3.0;
    }
    return p;
  }

  static spsph::NodeConstraints<D, MS> constraints_for(const Setup& s, const StageCase& c) {
    return c.constrained ? s.constraints : spsph::NodeConstraints<D, MS>();
  }

  /// The separate kernels, in the order of the solver's stage before the fused loops.
  template <class Material>
  static StageResult reference(const Setup& s, const StageCase& c, const Material& material) {
    const Exec exec;
    const Kernel kernel(h);
    const auto& nodes = s.nodes;
    const auto& points = s.points;
    const std::size_t n = nodes.size(), m = points.size();
    const spsph::TensorField<D, MS> none;
    Stress node_stress("ref.node_stress", n), stress_rate("ref.stress_rate", m);
    spsph::VectorField<D, MS> sp_velocity("ref.sp_velocity", m), acceleration("ref.acceleration", n);
    spsph::VectorField<D, MS> velocity_scratch("ref.velocity_scratch", n);  // apply_node_constraints writes it
    Kokkos::deep_copy(velocity_scratch, nodes.velocity);
    spsph::ScalarField<MS> plastic_rate("ref.plastic_rate", m), density_rate("ref.density_rate", m);
    spsph::TensorField<D, MS> grad("ref.velocity_gradient", m);

    spsph::interpolate(exec, spsph::InterpolationMethod::Shepard, s.point_to_nodes, points.position, nodes.position,
                       nodes.mass, nodes.density, kernel, nodes.velocity, sp_velocity);
    spsph::interpolate(exec, spsph::InterpolationMethod::Shepard, s.node_to_points, nodes.position, points.position,
                       points.mass, points.density, kernel, points.stress, node_stress);
    spsph::apply_node_constraints(exec, constraints_for(s, c), velocity_scratch, node_stress, 0.0);
    spsph::compute_stress_particle_node_rates(exec, s.node_to_points, s.node_to_nodes, nodes.position, nodes.velocity,
                                              nodes.mass, nodes.density, node_stress, points.position, points.mass,
                                              points.density, points.stress, kernel, parameters(c, material),
                                              acceleration, c.cspm_divergence ? s.node_cspm : none);
    spsph::compute_velocity_gradient(exec, s.point_to_nodes, points.position, sp_velocity, nodes.position,
                                     nodes.velocity, nodes.mass, nodes.density, kernel, grad,
                                     c.cspm_velocity_gradient ? s.point_cspm : none);
    spsph::compute_stress_rate(exec, grad, points.stress, points.plastic_strain, points.density, material, stage_time,
                               stress_rate, plastic_rate, density_rate);
    exec.fence();
    return {flatten(node_stress), flatten(acceleration), flatten(sp_velocity), flatten(stress_rate),
            flatten(plastic_rate)};
  }

  /// The solver's path: weights and pair caches built once, then the two fused loops.
  template <class Material>
  static StageResult fused(const Setup& s, const StageCase& c, const Material& material) {
    const Exec exec;
    const Kernel kernel(h);
    const auto& nodes = s.nodes;
    const auto& points = s.points;
    const std::size_t n = nodes.size(), m = points.size();
    const spsph::TensorField<D, MS> none;
    const auto node_phi =
        spsph::compute_interpolation_weights(exec, spsph::InterpolationMethod::Shepard, s.node_to_points,
                                             nodes.position, points.position, points.mass, points.density, kernel);
    const auto point_phi =
        spsph::compute_interpolation_weights(exec, spsph::InterpolationMethod::Shepard, s.point_to_nodes,
                                             points.position, nodes.position, nodes.mass, nodes.density, kernel);
    const auto node_pairs = spsph::make_transfer_pair_cache(exec, s.node_to_points, nodes.position, points.position,
                                                            kernel, node_phi, c.cspm_divergence ? s.node_cspm : none);
    const auto point_pairs =
        spsph::make_transfer_pair_cache(exec, s.point_to_nodes, points.position, nodes.position, kernel, point_phi,
                                        c.cspm_velocity_gradient ? s.point_cspm : none);
    Stress node_stress("fused.node_stress", n), stress_rate("fused.stress_rate", m);
    spsph::VectorField<D, MS> sp_velocity("fused.sp_velocity", m), acceleration("fused.acceleration", n);
    spsph::ScalarField<MS> plastic_rate("fused.plastic_rate", m);
    // Stale values in the outputs must not leak into the results.
    Kokkos::deep_copy(node_stress, 7.0);
    Kokkos::deep_copy(acceleration, 7.0);
    Kokkos::deep_copy(sp_velocity, 7.0);
    Kokkos::deep_copy(stress_rate, 7.0);
    Kokkos::deep_copy(plastic_rate, 7.0);
    spsph::PairKernelCache<2, MS> node_node_pairs;
    spsph::update_pair_kernel_cache(exec, s.node_to_nodes, nodes.position, nodes.position, kernel, node_node_pairs);
    const auto node_set = spsph::moving_particles(nodes.velocity, nodes.mass, nodes.density);
    spsph::ParticleVolumes<MS> point_volumes, node_volumes;
    spsph::update_particle_volumes(exec, points.mass, points.density, point_volumes);
    spsph::update_particle_volumes(exec, nodes.mass, nodes.density, node_volumes);
    spsph::stress_particle_node_stage(exec, s.node_to_points, node_pairs, s.node_to_nodes, node_node_pairs, node_set,
                                      spsph::stress_carriers(points.mass, points.density, point_volumes, points.stress),
                                      constraints_for(s, c), parameters(c, material), node_stress, acceleration);
    spsph::stress_particle_point_stage(exec, s.point_to_nodes, point_pairs, node_set, node_volumes.volume,
                                       points.stress, points.plastic_strain, material, stage_time, sp_velocity,
                                       stress_rate, plastic_rate);
    // The node loop over a SlicedPairCache of the node -> node list (where this build has SIMD lanes,
    // the AV 8 or 4 nodes at a time; else the scalar loop over the sliced layout): bitwise the same
    // node stress and acceleration, signs of zero included.
    spsph::SlicedPairCache<D, MS> sliced;
    spsph::update_sliced_pair_cache(exec, s.node_to_nodes, nodes.position, nodes.position, kernel, sliced);
    Stress node_stress_sliced("fused.node_stress_sliced", n);
    spsph::VectorField<D, MS> acceleration_sliced("fused.acceleration_sliced", n);
    Kokkos::deep_copy(node_stress_sliced, 7.0);
    Kokkos::deep_copy(acceleration_sliced, 7.0);
    spsph::stress_particle_node_stage(exec, s.node_to_points, node_pairs, s.node_to_nodes, sliced, node_set,
                                      spsph::stress_carriers(points.mass, points.density, point_volumes, points.stress),
                                      constraints_for(s, c), parameters(c, material), node_stress_sliced,
                                      acceleration_sliced);
    exec.fence();
    const auto bitwise_differences = [](const std::vector<Real>& a, const std::vector<Real>& b) {
      std::size_t differ = a.size() == b.size() ? 0 : a.size() + b.size();
      for (std::size_t k = 0; k < a.size() && k < b.size(); ++k)
        differ += a[k] != b[k] || std::signbit(a[k]) != std::signbit(b[k]);
      return differ;
    };
    EXPECT_EQ(bitwise_differences(flatten(acceleration_sliced), flatten(acceleration)), 0u)
        << c.name << ": acceleration over the sliced node pairs";
    EXPECT_EQ(bitwise_differences(flatten(node_stress_sliced), flatten(node_stress)), 0u)
        << c.name << ": node stress over the sliced node pairs";
    return {flatten(node_stress), flatten(acceleration), flatten(sp_velocity), flatten(stress_rate),
            flatten(plastic_rate)};
  }

  /// Runs every case on one layout and material; returns the largest relative difference.
  template <class Material>
  static Real check_all_cases(const Setup& s, const Material& material, const std::string& material_name,
                              bool plastic) {
    Real worst = 0;
    Real field_max[5] = {};
    int most_flowing = 0;
    std::vector<StageResult> references;
    const auto cases = stage_cases();
    for (const auto& c : cases) {
      const auto ref = reference(s, c, material);
      const auto got = fused(s, c, material);
      const std::string what = s.name + " " + material_name + " [" + c.name + "]";
      const Real d_stress = relative_difference(got.node_stress, ref.node_stress);
      const Real d_acc = relative_difference(got.acceleration, ref.acceleration);
      const Real d_vel = relative_difference(got.sp_velocity, ref.sp_velocity);
      const Real d_rate = relative_difference(got.stress_rate, ref.stress_rate);
      const Real d_plastic = relative_difference(got.plastic_rate, ref.plastic_rate);
      EXPECT_LE(d_stress, 1e-12) << what << ": node stress";
      EXPECT_LE(d_acc, 1e-12) << what << ": node acceleration";
      EXPECT_LE(d_vel, 1e-12) << what << ": stress-point velocity";
      EXPECT_LE(d_rate, 1e-12) << what << ": stress rate";
      EXPECT_LE(d_plastic, 1e-12) << what << ": plastic-strain rate";
      worst = std::max({worst, d_stress, d_acc, d_vel, d_rate, d_plastic});
      field_max[0] = std::max(field_max[0], d_stress);
      field_max[1] = std::max(field_max[1], d_acc);
      field_max[2] = std::max(field_max[2], d_vel);
      field_max[3] = std::max(field_max[3], d_rate);
      field_max[4] = std::max(field_max[4], d_plastic);

      // The constrained components are exactly zero on the fused path; without constraints the
      // same components are not.
      int zeroed = 0, nonzero_unconstrained = 0;
      for (std::size_t i = 0; i < s.zero_stress_mask.size(); ++i)
        for (int comp = 0; comp < ncomp; ++comp) {
          if (!(s.zero_stress_mask[i] & (1u << comp))) continue;
          const Real value = got.node_stress[i * ncomp + static_cast<std::size_t>(comp)];
          if (c.constrained) {
            EXPECT_EQ(value, 0.0) << what << ": node " << i << " component " << comp;
            ++zeroed;
          } else {
            nonzero_unconstrained += value != 0 ? 1 : 0;
          }
        }
      if (c.constrained) {
        EXPECT_GT(zeroed, 0) << what;
      } else {
        EXPECT_GT(nonzero_unconstrained, 0) << what;
      }
      // Drucker-Prager: some stress-points flow plastically, others do not.
      int flowing = 0;
      for (const Real rate : ref.plastic_rate) flowing += rate > 0 ? 1 : 0;
      most_flowing = std::max(most_flowing, flowing);
      if (plastic) {
        EXPECT_GT(flowing, 0) << what;
        EXPECT_LT(flowing, static_cast<int>(ref.plastic_rate.size())) << what;
      } else {
        EXPECT_EQ(flowing, 0) << what;
      }
      references.push_back(ref);
    }
    std::cout << "[ info     ] " << s.name << " " << material_name << ", all " << cases.size()
              << " cases, largest relative difference: node stress " << field_max[0] << ", acceleration "
              << field_max[1] << ", sp velocity " << field_max[2] << ", stress rate " << field_max[3]
              << ", plastic rate " << field_max[4] << " (stress-points flowing: up to " << most_flowing << " of "
              << s.points.size() << ")\n";
    // Every option changes what it should (so the comparisons above are not vacuous).
    const auto& base = references[0];
    EXPECT_GT(relative_difference(references[1].acceleration, base.acceleration), 1e-6) << "CSPM divergence";
    EXPECT_EQ(relative_difference(references[1].stress_rate, base.stress_rate), 0.0) << "CSPM divergence";
    EXPECT_GT(relative_difference(references[2].stress_rate, base.stress_rate), 1e-6) << "CSPM velocity gradient";
    EXPECT_EQ(relative_difference(references[2].acceleration, base.acceleration), 0.0) << "CSPM velocity gradient";
    EXPECT_GT(relative_difference(references[4].acceleration, base.acceleration), 1e-6) << "AV";
    EXPECT_GT(relative_difference(references[6].node_stress, base.node_stress), 1e-6) << "constraints";
    EXPECT_GT(relative_difference(references[6].acceleration, base.acceleration), 1e-6) << "constraints";
    return worst;
  }
};
TYPED_TEST_SUITE(StressParticleStageTest, StageBackends, spsph::test::BackendName);

TYPED_TEST(StressParticleStageTest, FusedLoopsEqualSeparateKernelsLinearElastic) {
  using T = TestFixture;
  Real worst = 0;
  for (const bool inside : {true, false}) {
    const auto s = T::make_setup(inside);
    worst = std::max(worst, T::check_all_cases(s, elastic_material(), "LinearElastic", false));
  }
  std::cout << "[ info     ] LinearElastic: largest relative difference fused vs separate " << worst << "\n";
}

TYPED_TEST(StressParticleStageTest, FusedLoopsEqualSeparateKernelsDruckerPrager) {
  using T = TestFixture;
  Real worst = 0;
  for (const bool inside : {true, false}) {
    const auto s = T::make_setup(inside);
    worst = std::max(worst, T::check_all_cases(s, drucker_prager_material(), "DruckerPrager", true));
  }
  std::cout << "[ info     ] DruckerPrager: largest relative difference fused vs separate " << worst << "\n";
}

TYPED_TEST(StressParticleStageTest, PairCacheHoldsRawAndCorrectedGradients) {
  using T = TestFixture;
  using Ex = typename T::Exec;
  using Space = typename T::MS;
  constexpr int Dim = T::D;
  const auto s = T::make_setup(true);
  const typename T::Kernel kernel(T::h);
  const auto phi = spsph::compute_interpolation_weights(Ex(), spsph::InterpolationMethod::Shepard, s.node_to_points,
                                                        s.nodes.position, s.points.position, s.points.mass,
                                                        s.points.density, kernel);
  const auto plain = spsph::make_transfer_pair_cache(Ex(), s.node_to_points, s.nodes.position, s.points.position,
                                                     kernel, phi, spsph::TensorField<Dim, Space>());
  const auto corrected = spsph::make_transfer_pair_cache(Ex(), s.node_to_points, s.nodes.position, s.points.position,
                                                         kernel, phi, s.node_cspm);
  // Without a correction the corrected gradient is the raw one (the same storage).
  EXPECT_EQ(plain.grad_w.data(), plain.grad_w_cspm.data());
  EXPECT_EQ(plain.phi.data(), phi.data());
  ASSERT_EQ(corrected.grad_w.extent(0), s.node_to_points.num_pairs());
  ASSERT_EQ(corrected.grad_w_cspm.extent(0), s.node_to_points.num_pairs());
  const auto offsets = spsph::test::to_host(s.node_to_points.offsets);
  const auto neighbours = spsph::test::to_host(s.node_to_points.neighbours);
  const auto xi = spsph::test::to_host(s.nodes.position);
  const auto xj = spsph::test::to_host(s.points.position);
  const auto correction = spsph::test::to_host(s.node_cspm);
  const auto raw = spsph::test::to_host(corrected.grad_w);
  const auto cor = spsph::test::to_host(corrected.grad_w_cspm);
  const auto raw_plain = spsph::test::to_host(plain.grad_w);
  Real worst = 0;
  for (std::size_t i = 0; i < s.nodes.size(); ++i)
    for (int k = offsets(i); k < offsets(i + 1); ++k) {
      spsph::Vec<Dim> xij;
      Real r2 = 0;
      for (int d = 0; d < Dim; ++d) {
        xij[d] = xi(i, d) - xj(neighbours(k), d);
        r2 += xij[d] * xij[d];
      }
      const auto dw = kernel.gradient(xij, std::sqrt(r2));
      Real scale = 0;
      for (int d = 0; d < Dim; ++d) scale = std::max(scale, std::abs(dw[d]));
      for (int b = 0; b < Dim; ++b) {
        Real expected = 0;
        for (int c = 0; c < Dim; ++c) expected += dw[c] * correction(i, c, b);
        const Real err =
            std::max({std::abs(raw(k, b) - dw[b]), std::abs(raw_plain(k, b) - dw[b]), std::abs(cor(k, b) - expected)}) /
            std::max(scale, Real(1));
        EXPECT_LE(err, 1e-13) << "pair " << k;
        worst = std::max(worst, err);
      }
    }
  std::cout << "[ info     ] corrected pair gradients vs host evaluation: " << worst << "\n";
}

// The per-step refresh fuses the weights and the gradients into one pass for Shepard and Average
// (MLS keeps two): it must give exactly what the two separate kernels give, on both lists, with
// and without a CSPM correction.
TYPED_TEST(StressParticleStageTest, FusedRefreshEqualsWeightsThenGradientsBitwise) {
  using T = TestFixture;
  using Ex = typename T::Exec;
  using Space = typename T::MS;
  constexpr int Dim = T::D;
  const typename T::Kernel kernel(T::h);
  const auto same = [](const auto& a, const auto& b, std::size_t n, const char* what) {
    const auto ha = spsph::test::to_host(a);
    const auto hb = spsph::test::to_host(b);
    int differing = 0;
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t d = 0; d < ha.extent(1); ++d) differing += ha(k, d) == hb(k, d) ? 0 : 1;
    EXPECT_EQ(differing, 0) << what;
  };
  for (const bool inside : {true, false}) {
    const auto s = T::make_setup(inside);
    for (const auto method :
         {spsph::InterpolationMethod::Shepard, spsph::InterpolationMethod::Average, spsph::InterpolationMethod::Mls})
      for (const bool cspm : {false, true}) {
        const auto correction = cspm ? s.node_cspm : spsph::TensorField<Dim, Space>();
        const auto phi =
            spsph::compute_interpolation_weights(Ex(), method, s.node_to_points, s.nodes.position, s.points.position,
                                                 s.points.mass, s.points.density, kernel);
        const auto separate = spsph::make_transfer_pair_cache(Ex(), s.node_to_points, s.nodes.position,
                                                              s.points.position, kernel, phi, correction);
        spsph::InterpolationWeights<Space> fused_phi;
        spsph::TransferPairCache<Dim, Space> fused;
        spsph::refresh_transfer_pairs(Ex(), method, s.node_to_points, s.nodes.position, s.points.position,
                                      s.points.mass, s.points.density, kernel, correction, fused_phi, fused);
        const std::size_t n = s.node_to_points.num_pairs();
        ASSERT_GE(fused_phi.extent(0), n);
        EXPECT_EQ(fused.phi.data(), fused_phi.data());
        const Kokkos::View<const Real**, Kokkos::LayoutLeft, Space> p1(phi.data(), n, 1), p2(fused_phi.data(), n, 1);
        const std::string label =
            std::string(spsph::to_string(method)) + (cspm ? " cspm" : "") + (inside ? " inside" : " outside");
        same(p1, p2, n, (label + ": phi").c_str());
        same(separate.grad_w, fused.grad_w, n, (label + ": grad_w").c_str());
        same(separate.grad_w_cspm, fused.grad_w_cspm, n, (label + ": grad_w_cspm").c_str());
      }
  }
}

}  // namespace
