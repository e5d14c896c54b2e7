// The node -> stress-point and stress-point -> node lists hold the same pairs; TransposedPairs.hpp
// builds the second as the transpose of the first, with a map of one list's pairs to the other's
// slots, and refresh_transfer_pairs_both_ways fills both transfer caches in one pass. Checked here
// against the list a grid search builds (the same rows, sorted), a brute-force search for each
// pair's transposed entry, and two separate refresh_transfer_pairs calls (bitwise, signs of zero included), on a
// 10 x 10 lattice of nodes with two stress-points each at (+-dx/3, 0) (exact zeros in y_ij along
// lattice rows) and on IIB stress-points with everything jittered, with lists built as a solver builds them (cell
// grids, radius = support x 1.1, so that some pairs lie beyond the support with W = grad W = 0), Shepard and Average
// weights, with and without CSPM on either list.

#include "TestCommon.hpp"

#include <spsph/core/Lattice.hpp>
#include <spsph/core/SmoothingKernel.hpp>
#include <spsph/core/StressPointLayout.hpp>
#include <spsph/kernels/CellGrid.hpp>
#include <spsph/kernels/CspmCorrection.hpp>
#include <spsph/kernels/InterpolationWeights.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/StressParticleStage.hpp>
#include <spsph/kernels/TransposedPairs.hpp>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace {

using spsph::Real;

template <class B>
class TransposedPairsTest : public ::testing::Test {
 protected:
  static constexpr int D = B::dim;
  using MS = typename B::memory_space;
  using Exec = typename B::exec_space;
  using Kernel = spsph::CubicSplineKernel<D>;
  static constexpr Real dx = 0.1;

  struct Sets {
    spsph::NodeSet<D, MS> nodes;
    spsph::StressPointSet<D, MS> points;
    spsph::NeighbourList<MS> node_to_points, point_to_nodes;  // both by grid search
    spsph::NeighbourList<MS> transposed;                      // transpose_neighbour_list(node_to_points)
    spsph::IndexField<MS> slots;                              // ... and its slot map
  };

  /// Nodes and IIB stress-points on a lattice, optionally jittered by up to 0.2 dx, with the two
  /// transfer lists of `radius`.
  static Sets make_sets(bool jitter, Real radius) {
    spsph::LatticeBlock<D> block;
    block.count = {10, 10};
    block.spacing = dx;
    block.density = 2000;
    Sets s;
    s.nodes = spsph::make_lattice_nodes<D, MS>(block);
    s.points = spsph::make_outside_stress_points<D, MS>(s.nodes, dx, spsph::OutsideConfiguration::IIB);
    if (!jitter) {
      // Each stress-point level with its owner node (offsets (+-dx/3, 0) instead of IIB's
      // diagonal): y_i - y_j is then an exact zero for pairs along a lattice row, whose sign of
      // zero the transposed gradient must reproduce.
      auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.points.position);
      const auto owner = spsph::test::to_host(s.points.owner);
      const auto xn = spsph::test::to_host(s.nodes.position);
      for (std::size_t j = 0; j < x.extent(0); ++j) {
        x(j, 0) = xn(owner(j), 0) + (j % 2 == 0 ? 1 : -1) * dx / 3;
        x(j, 1) = xn(owner(j), 1);
      }
      Kokkos::deep_copy(s.points.position, x);
    } else {
      spsph::test::Random rng(7);
      for (auto* x : {&s.nodes.position, &s.points.position}) {
        auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), *x);
        for (std::size_t i = 0; i < h.extent(0); ++i)
          for (int d = 0; d < D; ++d) h(i, d) += 0.2 * dx * (2 * rng.uniform() - 1);
        Kokkos::deep_copy(*x, h);
      }
      // Densities that differ per particle, so that a weight taken with the wrong set's volume shows.
      for (auto* rho : {&s.nodes.density, &s.points.density}) {
        auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), *rho);
        for (std::size_t i = 0; i < h.extent(0); ++i) h(i) *= 1 + 0.1 * rng.uniform();
        Kokkos::deep_copy(*rho, h);
      }
    }
    const auto node_grid = spsph::build_cell_grid(Exec(), s.nodes.position, radius);
    const auto point_grid = spsph::build_cell_grid(Exec(), s.points.position, radius);
    spsph::update_neighbour_list(Exec(), s.node_to_points, s.nodes.position, point_grid, radius);
    spsph::update_neighbour_list(Exec(), s.point_to_nodes, s.points.position, node_grid, radius);
    spsph::transpose_neighbour_list(Exec(), s.node_to_points, s.points.size(), s.transposed, s.slots);
    return s;
  }

  template <class V>
  static std::vector<Real> values(const V& v, std::size_t rows) {
    const auto h = spsph::test::to_host(v);
    std::vector<Real> out;
    for (std::size_t i = 0; i < rows; ++i) {
      if constexpr (static_cast<int>(V::rank) == 1)
        out.push_back(h(i));
      else
        for (std::size_t c = 0; c < h.extent(1); ++c) out.push_back(h(i, c));
    }
    return out;
  }

  /// Bitwise equality, so that -0 against +0 fails too.
  static void expect_bitwise_equal(const std::vector<Real>& got, const std::vector<Real>& ref, const char* what) {
    ASSERT_EQ(got.size(), ref.size()) << what;
    std::size_t differ = 0, first = got.size();
    for (std::size_t k = 0; k < got.size(); ++k)
      if (std::memcmp(&got[k], &ref[k], sizeof(Real)) != 0) {
        if (first == got.size()) first = k;
        ++differ;
      }
    EXPECT_EQ(differ, 0u) << what << ": first at " << first << ": " << (first < got.size() ? got[first] : 0) << " vs "
                          << (first < ref.size() ? ref[first] : 0);
  }
};

TYPED_TEST_SUITE(TransposedPairsTest, spsph::test::BackendsInDims<2>);

TYPED_TEST(TransposedPairsTest, TransposeHoldsTheSearchedRowsInAscendingOrder) {
  using T = TestFixture;
  const Real radius = 1.1 * typename T::Kernel(1.2 * T::dx).support_radius();
  for (const bool jitter : {false, true}) {
    const auto s = T::make_sets(jitter, radius);
    ASSERT_GT(s.node_to_points.num_pairs(), 0u);
    ASSERT_EQ(s.transposed.num_targets(), s.points.size());
    ASSERT_EQ(s.transposed.num_pairs(), s.point_to_nodes.num_pairs());
    EXPECT_EQ(s.transposed.radius, radius);
    const auto ref_off = spsph::test::to_host(s.point_to_nodes.offsets);
    const auto ref_nb = spsph::test::to_host(s.point_to_nodes.neighbours);
    const auto off = spsph::test::to_host(s.transposed.offsets);
    const auto nb = spsph::test::to_host(s.transposed.neighbours);
    for (std::size_t j = 0; j < s.points.size(); ++j) {
      std::vector<int> ref(ref_nb.data() + ref_off(j), ref_nb.data() + ref_off(j + 1));
      std::sort(ref.begin(), ref.end());
      const std::vector<int> got(nb.data() + off(j), nb.data() + off(j + 1));
      ASSERT_EQ(got, ref) << "row of stress-point " << j << " (the searched row, sorted)";
    }
  }
}

TYPED_TEST(TransposedPairsTest, BlockedAndAtomicFillsGiveTheSameList) {
  using T = TestFixture;
  using E = typename T::Exec;
  const Real radius = 1.1 * typename T::Kernel(1.2 * T::dx).support_radius();
  for (const bool jitter : {false, true}) {
    const auto s = T::make_sets(jitter, radius);
    std::vector<std::vector<int>> results;
    for (const auto fill : {spsph::TransposeFill::Blocked, spsph::TransposeFill::Atomic}) {
      spsph::NeighbourList<typename T::MS> transposed;
      spsph::IndexField<typename T::MS> slots;
      spsph::transpose_neighbour_list(E(), s.node_to_points, s.points.size(), transposed, slots, fill);
      const auto off = spsph::test::to_host(transposed.offsets);
      const auto nb = spsph::test::to_host(transposed.neighbours);
      const auto sl = spsph::test::to_host(slots);
      results.emplace_back(off.data(), off.data() + off.extent(0));
      results.back().insert(results.back().end(), nb.data(), nb.data() + transposed.num_pairs());
      results.back().insert(results.back().end(), sl.data(), sl.data() + transposed.num_pairs());
    }
    EXPECT_EQ(results[0], results[1]) << (jitter ? "jittered" : "lattice");
  }
}

TYPED_TEST(TransposedPairsTest, SlotsPointAtTheSamePairInTheOtherList) {
  using T = TestFixture;
  const Real radius = 1.1 * typename T::Kernel(1.2 * T::dx).support_radius();
  for (const bool jitter : {false, true}) {
    const auto s = T::make_sets(jitter, radius);
    const auto a_off = spsph::test::to_host(s.node_to_points.offsets);
    const auto a_nb = spsph::test::to_host(s.node_to_points.neighbours);
    const auto b_off = spsph::test::to_host(s.transposed.offsets);
    const auto b_nb = spsph::test::to_host(s.transposed.neighbours);
    const auto slot = spsph::test::to_host(s.slots);
    ASSERT_GT(s.node_to_points.num_pairs(), 0u);
    std::vector<int> hits(s.transposed.num_pairs(), 0);
    for (std::size_t i = 0; i + 1 < a_off.extent(0); ++i)
      for (int k = a_off(i); k < a_off(i + 1); ++k) {
        const int j = a_nb(k);
        int expected = -1;  // brute force: the entry of target j whose source is i
        for (int t = b_off(j); t < b_off(j + 1); ++t)
          if (b_nb(t) == static_cast<int>(i)) expected = t;
        ASSERT_GE(expected, 0) << "pair " << i << "-" << j << " missing from the transposed list";
        EXPECT_EQ(slot(k), expected) << "pair " << k;
        ++hits[expected];
      }
    for (const int h : hits) EXPECT_EQ(h, 1) << "every transposed slot receives exactly one pair";
  }
}

TYPED_TEST(TransposedPairsTest, StorageIsReusedAndSourcesOutOfRangeAreRefused) {
  using T = TestFixture;
  using E = typename T::Exec;
  const Real radius = 1.1 * typename T::Kernel(1.2 * T::dx).support_radius();
  auto s = T::make_sets(true, radius);
  // Transposing again into the same storage (a solver's rebuild) gives the same list and slots.
  const auto first = spsph::test::to_host(s.transposed.neighbours);
  const auto first_slots = spsph::test::to_host(s.slots);
  const auto* storage = s.transposed.neighbours.data();
  spsph::transpose_neighbour_list(E(), s.node_to_points, s.points.size(), s.transposed, s.slots);
  EXPECT_EQ(s.transposed.neighbours.data(), storage);
  const auto again = spsph::test::to_host(s.transposed.neighbours);
  const auto again_slots = spsph::test::to_host(s.slots);
  for (std::size_t t = 0; t < s.transposed.num_pairs(); ++t) {
    ASSERT_EQ(again(t), first(t)) << "entry " << t;
    ASSERT_EQ(again_slots(t), first_slots(t)) << "slot " << t;
  }
  // Fewer sources than the list names: refused, not written out of bounds.
  for (const auto fill : {spsph::TransposeFill::Blocked, spsph::TransposeFill::Atomic})
    EXPECT_THROW(
        spsph::transpose_neighbour_list(E(), s.node_to_points, s.points.size() - 1, s.transposed, s.slots, fill),
        std::invalid_argument);
}

TYPED_TEST(TransposedPairsTest, BothWaysRefreshIsBitwiseTheTwoSeparateRefreshes) {
  using T = TestFixture;
  using E = typename T::Exec;
  using M = typename T::MS;
  const typename T::Kernel kernel(1.2 * T::dx);
  const Real radius = 1.1 * kernel.support_radius();
  for (const bool jitter : {false, true})
    for (const auto method : {spsph::InterpolationMethod::Shepard, spsph::InterpolationMethod::Average})
      for (const int cspm : {0, 1, 2, 3}) {  // bit 0: on the node list, bit 1: on the stress-point list
        SCOPED_TRACE(::testing::Message() << (jitter ? "jittered" : "lattice") << ", "
                                          << (method == spsph::InterpolationMethod::Shepard ? "Shepard" : "Average")
                                          << ", CSPM bits " << cspm);
        const auto s = T::make_sets(jitter, radius);
        const std::size_t n = s.nodes.size(), m = s.points.size();
        spsph::TensorField<T::D, M> node_cspm, point_cspm;
        if (cspm & 1) {
          node_cspm = spsph::TensorField<T::D, M>("node_cspm", n);
          spsph::compute_cspm_correction(E(), s.node_to_points, s.nodes.position, s.points.position, s.points.mass,
                                         s.points.density, kernel, node_cspm);
        }
        if (cspm & 2) {
          point_cspm = spsph::TensorField<T::D, M>("point_cspm", m);
          spsph::compute_cspm_correction(E(), s.transposed, s.points.position, s.nodes.position, s.nodes.mass,
                                         s.nodes.density, kernel, point_cspm);
        }
        spsph::InterpolationWeights<M> node_phi, point_phi, node_phi_ref, point_phi_ref;
        spsph::TransferPairCache<T::D, M> node_pairs, point_pairs, node_pairs_ref, point_pairs_ref;
        spsph::refresh_transfer_pairs(E(), method, s.node_to_points, s.nodes.position, s.points.position, s.points.mass,
                                      s.points.density, kernel, node_cspm, node_phi_ref, node_pairs_ref);
        spsph::refresh_transfer_pairs(E(), method, s.transposed, s.points.position, s.nodes.position, s.nodes.mass,
                                      s.nodes.density, kernel, point_cspm, point_phi_ref, point_pairs_ref);
        spsph::refresh_transfer_pairs_both_ways(E(), method, s.node_to_points, s.transposed, s.slots, s.nodes.position,
                                                s.nodes.mass, s.nodes.density, s.points.position, s.points.mass,
                                                s.points.density, kernel, node_cspm, point_cspm, node_phi, node_pairs,
                                                point_phi, point_pairs);
        const std::size_t pairs = s.node_to_points.num_pairs();
        T::expect_bitwise_equal(T::values(node_phi, pairs), T::values(node_phi_ref, pairs), "node phi");
        T::expect_bitwise_equal(T::values(point_phi, pairs), T::values(point_phi_ref, pairs), "stress-point phi");
        T::expect_bitwise_equal(T::values(node_pairs.grad_w, pairs), T::values(node_pairs_ref.grad_w, pairs),
                                "node grad W");
        T::expect_bitwise_equal(T::values(point_pairs.grad_w, pairs), T::values(point_pairs_ref.grad_w, pairs),
                                "stress-point grad W");
        T::expect_bitwise_equal(T::values(node_pairs.grad_w_cspm, pairs), T::values(node_pairs_ref.grad_w_cspm, pairs),
                                "node corrected grad W");
        T::expect_bitwise_equal(T::values(point_pairs.grad_w_cspm, pairs),
                                T::values(point_pairs_ref.grad_w_cspm, pairs), "stress-point corrected grad W");
        // Not vacuous: weights that sum to one per target, pairs beyond the support with W = 0,
        // and (on the lattice) gradients with an exact zero component, whose sign is compared.
        const auto phi = T::values(point_phi, pairs);
        std::size_t zero_weights = 0;
        for (const Real p : phi) zero_weights += p == 0 ? 1 : 0;
        EXPECT_GT(zero_weights, 0u) << "no pair beyond the support: the skin's pairs are not exercised";
        if (!jitter) {
          std::size_t zero_components = 0;
          for (const Real g : T::values(point_pairs.grad_w, pairs)) zero_components += g == 0 ? 1 : 0;
          EXPECT_GT(zero_components, 2 * zero_weights) << "no lattice-aligned pairs";
        }
      }
}

}  // namespace
