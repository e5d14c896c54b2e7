// Precomputed interpolation weights (InterpolationWeights.hpp) against the direct kernels: for the
// Average, Shepard and MLS methods, apply_interpolation_weights(compute_interpolation_weights(...))
// equals interpolate(...) on random fields, in both directions (nodes -> stress-points and
// stress-points -> nodes), on the inside SP2 / SP3 and outside IIB layouts, boundary targets
// included, also with a neighbour list that holds pairs beyond the support; the weights of every
// method sum to one, Average and Shepard weights are non-negative, pairs with W = 0 get phi = 0, and
// MLS weights reproduce linear fields to round-off. Owner weights reproduce transfer_by_owner
// (tests/reference/StressParticleReferenceRates.hpp) on the 1D Dyka bar and on a 2D IIB layout. 1D and 2D only: the
// stress-point layouts are not defined in 3D.

#include "BarAnalytic.hpp"
#include "TestCommon.hpp"
#include "reference/DirectInterpolation.hpp"
#include "reference/StressParticleReferenceRates.hpp"

#include <spsph/core/Lattice.hpp>
#include <spsph/core/SmoothingKernel.hpp>
#include <spsph/core/StressPointLayout.hpp>
#include <spsph/kernels/InterpolationWeights.hpp>
#include <spsph/kernels/NeighbourList.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace {

using spsph::InterpolationMethod;
using spsph::Real;

using WeightBackends = spsph::test::BackendsInDims<1, 2>;

const InterpolationMethod all_methods[] = {InterpolationMethod::Average, InterpolationMethod::Shepard,
                                           InterpolationMethod::Mls};

template <class B>
class InterpolationWeightsTest : public ::testing::Test {
 protected:
  static constexpr int D = B::dim;
  using MS = typename B::memory_space;
  using Exec = typename B::exec_space;
  using HostField = Kokkos::View<Real**, Kokkos::LayoutLeft, Kokkos::HostSpace>;

  static constexpr Real dx = 0.1;
  static constexpr Real lo = -0.3;
  static int nodes_per_axis() { return D == 1 ? 16 : 10; }
  static Real hi() { return lo + (nodes_per_axis() - 1) * dx; }

  struct Particles {
    std::string name;
    spsph::VectorField<D, MS> position;
    spsph::ScalarField<MS> mass;
    spsph::ScalarField<MS> density;
    std::size_t size() const { return position.extent(0); }
  };

  static spsph::LatticeBlock<D> block() {
    spsph::LatticeBlock<D> b;
    for (int d = 0; d < D; ++d) {
      b.count[d] = nodes_per_axis();
      b.origin[d] = lo;
    }
    b.spacing = dx;
    b.density = 1900;
    return b;
  }

  static Particles make_nodes() {
    const auto n = spsph::make_lattice_nodes<D, MS>(block());
    return {"nodes", n.position, n.mass, n.density};
  }

  /// Inside SP2 (and SP3 in 2D, where it is defined) and outside IIB at r = dx / 3.
  static std::vector<Particles> stress_point_sets() {
    using spsph::InsideConfiguration;
    std::vector<InsideConfiguration> inside = {InsideConfiguration::SP2};
    if constexpr (D == 2) inside.push_back(InsideConfiguration::SP3);
    std::vector<Particles> sets;
    for (const auto c : inside) {
      const auto sp = spsph::make_inside_stress_points<D, MS>(block(), c);
      sets.push_back({spsph::to_string(c), sp.position, sp.mass, sp.density});
    }
    const auto nodes = spsph::make_lattice_nodes<D, MS>(block());
    const auto sp = spsph::make_outside_stress_points<D, MS>(nodes, dx, spsph::OutsideConfiguration::IIB);
    sets.push_back({"IIB", sp.position, sp.mass, sp.density});
    return sets;
  }

  static spsph::MultiField<MS> random_field(std::size_t n, int ncomp, std::uint64_t seed) {
    spsph::MultiField<MS> f("f", n, ncomp);
    auto fh = Kokkos::create_mirror_view(f);
    spsph::test::Random rng(seed);
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < ncomp; ++c) fh(i, c) = 2 * rng.uniform() - 1;
    Kokkos::deep_copy(f, fh);
    return f;
  }

  /// f_c(x) = (3 - c) + (c + 1) sum_d (0.7 - 0.4 d) x_d.
  static Real linear(const Real* x, int c) {
    Real f = 3.0 - c;
    for (int d = 0; d < D; ++d) f += (c + 1) * (0.7 - 0.4 * d) * x[d];
    return f;
  }

  static spsph::MultiField<MS> linear_field(const Particles& p, int ncomp) {
    spsph::MultiField<MS> f("f", p.size(), ncomp);
    auto fh = Kokkos::create_mirror_view(f);
    const auto xh = spsph::test::to_host(p.position);
    for (std::size_t i = 0; i < p.size(); ++i) {
      Real x[2] = {};
      for (int d = 0; d < D; ++d) x[d] = xh(i, d);
      for (int c = 0; c < ncomp; ++c) fh(i, c) = linear(x, c);
    }
    Kokkos::deep_copy(f, fh);
    return f;
  }

  static spsph::NeighbourList<MS> list_for(const Particles& targets, const Particles& sources, Real radius) {
    return spsph::find_neighbours(Exec(), targets.position, sources.position, radius);
  }

  static HostField direct(InterpolationMethod method, const spsph::NeighbourList<MS>& list, const Particles& targets,
                          const Particles& sources, const spsph::CubicSplineKernel<D>& kernel,
                          const spsph::MultiField<MS>& f) {
    spsph::MultiField<MS> out("direct", targets.size(), f.extent(1));
    Kokkos::deep_copy(out, -123.0);
    spsph::interpolate(Exec(), method, list, targets.position, sources.position, sources.mass, sources.density, kernel,
                       f, out);
    Kokkos::fence();
    HostField h("direct_host", targets.size(), f.extent(1));
    Kokkos::deep_copy(h, out);
    return h;
  }

  static HostField applied(const spsph::NeighbourList<MS>& list, const spsph::InterpolationWeights<MS>& phi,
                           const spsph::MultiField<MS>& f) {
    spsph::MultiField<MS> out("applied", list.num_targets(), f.extent(1));
    Kokkos::deep_copy(out, -321.0);
    spsph::apply_interpolation_weights(Exec(), list, phi, f, out);
    Kokkos::fence();
    HostField h("applied_host", list.num_targets(), f.extent(1));
    Kokkos::deep_copy(h, out);
    return h;
  }

  /// Targets whose kernel support reaches past the lattice: their neighbourhoods are truncated.
  template <class HostView>
  static bool boundary_target(const HostView& x, std::size_t i, Real radius) {
    bool boundary = false;
    for (int d = 0; d < D; ++d) boundary = boundary || x(i, d) - radius < lo || x(i, d) + radius > hi();
    return boundary;
  }
};
TYPED_TEST_SUITE(InterpolationWeightsTest, WeightBackends, spsph::test::BackendName);

TYPED_TEST(InterpolationWeightsTest, AppliedWeightsEqualDirectInterpolation) {
  using T = TestFixture;
  using Ex = typename T::Exec;
  const auto nodes = T::make_nodes();
  const spsph::CubicSplineKernel<T::D> kernel(1.2 * T::dx);
  const int ncomp = T::D == 1 ? 3 : 4;
  Real worst = 0, worst_boundary = 0;
  for (const auto& sp : T::stress_point_sets()) {
    for (const bool to_stress_points : {true, false}) {
      const auto& targets = to_stress_points ? sp : nodes;
      const auto& sources = to_stress_points ? nodes : sp;
      const auto f = T::random_field(sources.size(), ncomp, 31 + sources.size() + (to_stress_points ? 0 : 7));
      const auto x = spsph::test::to_host(targets.position);
      int boundary_targets = 0;
      for (std::size_t i = 0; i < targets.size(); ++i)
        boundary_targets += T::boundary_target(x, i, kernel.support_radius()) ? 1 : 0;
      EXPECT_GT(boundary_targets, 0) << sources.name << " -> " << targets.name;
      // A list with a 30% skin too: its extra pairs (W = 0) must not change anything.
      for (const Real list_factor : {Real(1), Real(1.3)}) {
        const auto list = T::list_for(targets, sources, list_factor * kernel.support_radius());
        for (const auto method : all_methods) {
          const auto phi = spsph::compute_interpolation_weights(Ex(), method, list, targets.position, sources.position,
                                                                sources.mass, sources.density, kernel);
          ASSERT_EQ(phi.extent(0), list.num_pairs());
          const auto expected = T::direct(method, list, targets, sources, kernel, f);
          const auto got = T::applied(list, phi, f);
          Real err = 0, err_boundary = 0;
          for (std::size_t i = 0; i < targets.size(); ++i)
            for (int c = 0; c < ncomp; ++c) {
              const Real e = std::abs(got(i, c) - expected(i, c)) / std::max(Real(1), std::abs(expected(i, c)));
              err = std::max(err, e);
              if (T::boundary_target(x, i, kernel.support_radius())) err_boundary = std::max(err_boundary, e);
            }
          EXPECT_LE(err, 1e-13) << spsph::to_string(method) << " " << sources.name << " -> " << targets.name
                                << " list factor " << list_factor;
          worst = std::max(worst, err);
          worst_boundary = std::max(worst_boundary, err_boundary);
        }
      }
    }
  }
  std::cout << "[ info     ] applied weights vs interpolate: largest relative difference " << worst
            << " (at boundary targets " << worst_boundary << ")\n";
}

TYPED_TEST(InterpolationWeightsTest, WeightsSumToOneAndMlsReproducesLinearFields) {
  using T = TestFixture;
  using Ex = typename T::Exec;
  const auto nodes = T::make_nodes();
  const spsph::CubicSplineKernel<T::D> kernel(1.2 * T::dx);
  Real worst_sum = 0, worst_linear = 0, worst_linear_boundary = 0;
  for (const auto& sp : T::stress_point_sets()) {
    for (const bool to_stress_points : {true, false}) {
      const auto& targets = to_stress_points ? sp : nodes;
      const auto& sources = to_stress_points ? nodes : sp;
      const auto list = T::list_for(targets, sources, 1.3 * kernel.support_radius());
      const auto offsets = spsph::test::to_host(list.offsets);
      const auto neighbours = spsph::test::to_host(list.neighbours);
      const auto xt = spsph::test::to_host(targets.position);
      const auto xs = spsph::test::to_host(sources.position);
      for (const auto method : all_methods) {
        const auto phi = spsph::test::to_host(spsph::compute_interpolation_weights(
            Ex(), method, list, targets.position, sources.position, sources.mass, sources.density, kernel));
        int outside_support = 0;
        for (std::size_t i = 0; i < targets.size(); ++i) {
          Real sum = 0;
          for (int k = offsets(i); k < offsets(i + 1); ++k) {
            Real r2 = 0;
            for (int d = 0; d < T::D; ++d) {
              const Real dd = xt(i, d) - xs(neighbours(k), d);
              r2 += dd * dd;
            }
            if (!(kernel.value(std::sqrt(r2)) > 0)) {
              ++outside_support;
              EXPECT_EQ(phi(k), 0.0) << spsph::to_string(method) << " pair " << k << " beyond the support";
            }
            if (method != InterpolationMethod::Mls) {
              EXPECT_GE(phi(k), 0.0) << spsph::to_string(method);
            }
            sum += phi(k);
          }
          EXPECT_NEAR(sum, 1.0, 1e-13) << spsph::to_string(method) << " " << sources.name << " -> " << targets.name
                                       << " target " << i;
          worst_sum = std::max(worst_sum, std::abs(sum - 1));
        }
        EXPECT_GT(outside_support, 0);  // the skin really put pairs beyond the support in the list
      }
      // MLS: linear fields to round-off at every target, boundaries and corners included.
      const int ncomp = 3;
      const auto phi = spsph::compute_interpolation_weights(Ex(), InterpolationMethod::Mls, list, targets.position,
                                                            sources.position, sources.mass, sources.density, kernel);
      const auto got = T::applied(list, phi, T::linear_field(sources, ncomp));
      Real err = 0;
      for (std::size_t i = 0; i < targets.size(); ++i) {
        Real x[2] = {};
        for (int d = 0; d < T::D; ++d) x[d] = xt(i, d);
        for (int c = 0; c < ncomp; ++c) {
          const Real expected = T::linear(x, c);
          const Real e = std::abs(got(i, c) - expected) / std::max(Real(1), std::abs(expected));
          err = std::max(err, e);
          if (T::boundary_target(xt, i, kernel.support_radius()))
            worst_linear_boundary = std::max(worst_linear_boundary, e);
        }
      }
      EXPECT_LE(err, 1e-13) << "MLS linear field " << sources.name << " -> " << targets.name;
      worst_linear = std::max(worst_linear, err);
    }
  }
  std::cout << "[ info     ] largest |sum phi - 1| " << worst_sum << "; MLS linear-field relative error "
            << worst_linear << " (at boundary targets " << worst_linear_boundary << ")\n";
}

TYPED_TEST(InterpolationWeightsTest, OwnerWeightsEqualTransferByOwner) {
  using T = TestFixture;
  constexpr int Dim = T::D;
  using Space = typename T::MS;
  using Ex = typename T::Exec;
  // 1D: the Dyka bar (41 nodes, h = dx, two stress-points per node at +-dx/4). 2D: a 10 x 10
  // lattice with the IIB layout at r = dx / 3 and h = 1.2 dx.
  spsph::NodeSet<Dim, Space> nodes;
  Real spacing = T::dx, h = 1.2 * T::dx;
  spsph::StressPointLayoutOptions layout;
  if constexpr (Dim == 1) {
    const int n = 41;
    nodes = spsph::test::dyka_bar_nodes<Space>(n);
    spacing = spsph::test::dyka_bar_length / (n - 1);
    h = spacing;
    layout.offset_fraction = 0.25;
  } else {
    nodes = spsph::make_lattice_nodes<Dim, Space>(T::block());
  }
  const auto points =
      spsph::make_outside_stress_points<Dim, Space>(nodes, spacing, spsph::OutsideConfiguration::IIB, layout);
  constexpr int per_node = 2;
  ASSERT_EQ(points.size(), per_node * nodes.size());
  constexpr int ncomp = spsph::StressLayout<Dim>::count;
  {
    spsph::test::Random rng(2024);
    auto u = Kokkos::create_mirror_view(nodes.velocity);
    for (std::size_t i = 0; i < nodes.size(); ++i)
      for (int d = 0; d < Dim; ++d) u(i, d) = 10 * (2 * rng.uniform() - 1);
    Kokkos::deep_copy(nodes.velocity, u);
    auto s = Kokkos::create_mirror_view(points.stress);
    for (std::size_t j = 0; j < points.size(); ++j)
      for (int c = 0; c < ncomp; ++c) s(j, c) = 1e6 * (2 * rng.uniform() - 1);
    Kokkos::deep_copy(points.stress, s);
  }
  const spsph::CubicSplineKernel<Dim> kernel(h);
  const Real radius = kernel.support_radius();
  const auto node_to_points = spsph::find_neighbours(Ex(), nodes.position, points.position, radius);
  const auto point_to_nodes = spsph::find_neighbours(Ex(), points.position, nodes.position, radius);

  // Reference: the owner transfer itself.
  spsph::VectorField<Dim, Space> sp_velocity_ref("sp_velocity_ref", points.size());
  spsph::ComponentField<ncomp, Space> node_stress_ref("node_stress_ref", nodes.size());
  spsph::transfer_by_owner(Ex(), points.owner, per_node, nodes.velocity, sp_velocity_ref, points.stress,
                           node_stress_ref);
  // Weights: velocity onto the stress-points (targets are stress-points), stress onto the nodes.
  const auto phi_velocity = spsph::compute_owner_weights(Ex(), point_to_nodes, points.owner, false);
  const auto phi_stress = spsph::compute_owner_weights(Ex(), node_to_points, points.owner, true);
  spsph::VectorField<Dim, Space> sp_velocity("sp_velocity", points.size());
  spsph::ComponentField<ncomp, Space> node_stress("node_stress", nodes.size());
  spsph::apply_interpolation_weights(Ex(), point_to_nodes, phi_velocity, nodes.velocity, sp_velocity);
  spsph::apply_interpolation_weights(Ex(), node_to_points, phi_stress, points.stress, node_stress);
  Kokkos::fence();

  const auto vr = spsph::test::to_host(sp_velocity_ref), v = spsph::test::to_host(sp_velocity);
  const auto sr = spsph::test::to_host(node_stress_ref), s = spsph::test::to_host(node_stress);
  Real velocity_err = 0, stress_err = 0;
  for (std::size_t j = 0; j < points.size(); ++j)
    for (int d = 0; d < Dim; ++d) velocity_err = std::max(velocity_err, std::abs(v(j, d) - vr(j, d)) / 10);
  for (std::size_t i = 0; i < nodes.size(); ++i)
    for (int c = 0; c < ncomp; ++c) stress_err = std::max(stress_err, std::abs(s(i, c) - sr(i, c)) / 1e6);
  EXPECT_LE(velocity_err, 1e-15);
  EXPECT_LE(stress_err, 1e-15);

  // The weights themselves: one pair of weight 1 per stress-point (its owner), per_node pairs of
  // weight 1 / per_node per node (its own stress-points: the owner is always inside the support).
  const auto owner = spsph::test::to_host(points.owner);
  const auto pv = spsph::test::to_host(phi_velocity), ps = spsph::test::to_host(phi_stress);
  {
    const auto offsets = spsph::test::to_host(point_to_nodes.offsets);
    const auto neighbours = spsph::test::to_host(point_to_nodes.neighbours);
    for (std::size_t j = 0; j < points.size(); ++j) {
      int ones = 0;
      for (int k = offsets(j); k < offsets(j + 1); ++k) {
        const bool mine = neighbours(k) == owner(j);
        EXPECT_EQ(pv(k), mine ? 1.0 : 0.0) << "stress-point " << j;
        ones += mine ? 1 : 0;
      }
      EXPECT_EQ(ones, 1) << "stress-point " << j;
    }
  }
  {
    const auto offsets = spsph::test::to_host(node_to_points.offsets);
    const auto neighbours = spsph::test::to_host(node_to_points.neighbours);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      int owned = 0;
      for (int k = offsets(i); k < offsets(i + 1); ++k) {
        const bool mine = owner(neighbours(k)) == static_cast<int>(i);
        EXPECT_EQ(ps(k), mine ? 1.0 / per_node : 0.0) << "node " << i;
        owned += mine ? 1 : 0;
      }
      EXPECT_EQ(owned, per_node) << "node " << i;
    }
  }
  std::cout << "[ info     ] owner weights vs transfer_by_owner: velocity " << velocity_err << ", stress " << stress_err
            << " (relative to the field scale)\n";
}

TEST(InterpolationWeights, ApplyRejectsMismatchedFields) {
  using HS = Kokkos::HostSpace;
  using HostExec = Kokkos::DefaultHostExecutionSpace;
  spsph::VectorField<2, HS> x("x", 3), t("t", 2);
  spsph::ScalarField<HS> m("m", 3), rho("rho", 3);
  Kokkos::deep_copy(m, 1.0);
  Kokkos::deep_copy(rho, 1.0);
  const spsph::CubicSplineKernel<2> w(0.6);
  const auto list = spsph::find_neighbours(HostExec(), t, x, w.support_radius());
  const auto phi =
      spsph::compute_interpolation_weights(HostExec(), InterpolationMethod::Shepard, list, t, x, m, rho, w);
  spsph::MultiField<HS> f("f", 3, 2), ok("ok", 2, 2), wrong_rows("out", 3, 2), wrong_cols("out", 2, 1),
      too_many("f", 3, spsph::max_interpolated_components + 1),
      too_many_out("out", 2, spsph::max_interpolated_components + 1);
  EXPECT_NO_THROW(spsph::apply_interpolation_weights(HostExec(), list, phi, f, ok));
  EXPECT_THROW(spsph::apply_interpolation_weights(HostExec(), list, phi, f, wrong_rows), std::invalid_argument);
  EXPECT_THROW(spsph::apply_interpolation_weights(HostExec(), list, phi, f, wrong_cols), std::invalid_argument);
  EXPECT_THROW(spsph::apply_interpolation_weights(HostExec(), list, phi, too_many, too_many_out),
               std::invalid_argument);
  const spsph::InterpolationWeights<HS> short_phi("short", list.num_pairs() > 0 ? list.num_pairs() - 1 : 0);
  if (list.num_pairs() > 0) {
    EXPECT_THROW(spsph::apply_interpolation_weights(HostExec(), list, short_phi, f, ok), std::invalid_argument);
  }
}

}  // namespace
