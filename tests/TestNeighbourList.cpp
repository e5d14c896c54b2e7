// Neighbour lists against a brute-force O(N^2) search: random and lattice sets, one set and two
// sets, self pairs in and out, and the edge cases (empty sets, one cell, particles exactly on cell
// faces and at exactly the radius, particles that left the original box, far-away queries).

#include "BruteForce.hpp"
#include "TestCommon.hpp"

#include <spsph/core/Lattice.hpp>
#include <spsph/kernels/NeighbourList.hpp>

namespace {

using spsph::Real;
using spsph::SelfPairs;

template <class B>
class NeighbourListTest : public ::testing::Test {
 protected:
  static constexpr int D = B::dim;
  using MS = typename B::memory_space;
  using Exec = typename B::exec_space;
  using Points = spsph::VectorField<D, MS>;

  /// Builds the list both ways and compares, per target, the neighbour sets.
  static void expect_matches_brute_force(const Points& targets, const Points& sources, Real radius, SelfPairs self,
                                         std::size_t min_pairs = 0) {
    const auto list = spsph::find_neighbours(Exec(), targets, sources, radius, self);
    const auto expected = spsph::test::brute_force_neighbours(
        spsph::test::to_host(targets), spsph::test::to_host(sources), D, radius, self == SelfPairs::Exclude);
    const auto actual = spsph::test::sorted_neighbours(list);
    ASSERT_EQ(actual.size(), expected.size());
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < expected.size(); ++i) {
      EXPECT_EQ(actual[i], expected[i]) << "target " << i;
      pairs += expected[i].size();
    }
    EXPECT_EQ(list.num_pairs(), pairs);
    EXPECT_GE(pairs, min_pairs) << "test set too sparse to mean anything";
  }

  static Points lattice(int n, Real dx, Real offset = 0) {
    spsph::LatticeBlock<D> b;
    for (int d = 0; d < D; ++d) {
      b.count[d] = n;
      b.origin[d] = offset;
    }
    b.spacing = dx;
    b.density = 1;
    return spsph::make_lattice_nodes<D, MS>(b).position;
  }
};
TYPED_TEST_SUITE(NeighbourListTest, spsph::test::BackendsAndDims, spsph::test::BackendName);

TYPED_TEST(NeighbourListTest, RandomSetSelfQueryIncludingSelf) {
  const auto x = spsph::test::random_points<TestFixture::D, typename TestFixture::MS>(1500, 0.0, 1.0, 3);
  TestFixture::expect_matches_brute_force(x, x, 0.12, SelfPairs::Include, 1500);
}

TYPED_TEST(NeighbourListTest, RandomSetSelfQueryExcludingSelf) {
  const auto x = spsph::test::random_points<TestFixture::D, typename TestFixture::MS>(1500, 0.0, 1.0, 4);
  TestFixture::expect_matches_brute_force(x, x, 0.12, SelfPairs::Exclude, 500);
}

TYPED_TEST(NeighbourListTest, TwoDifferentSets) {
  // Stress-points against nodes, with the stress-points reaching past the nodes' box.
  const auto nodes = spsph::test::random_points<TestFixture::D, typename TestFixture::MS>(1000, 0.0, 1.0, 5);
  const auto points = spsph::test::random_points<TestFixture::D, typename TestFixture::MS>(700, -0.2, 1.4, 6);
  TestFixture::expect_matches_brute_force(points, nodes, 0.1, SelfPairs::Include, 300);
  TestFixture::expect_matches_brute_force(nodes, points, 0.1, SelfPairs::Include, 300);
}

TYPED_TEST(NeighbourListTest, LatticeWithSupportTwoH) {
  // h = 1.2 dx, support 2h: the usual SPH neighbourhood.
  const Real dx = 0.1;
  const auto x = TestFixture::lattice(TestFixture::D == 3 ? 9 : 17, dx);
  TestFixture::expect_matches_brute_force(x, x, 2.4 * dx, SelfPairs::Include, x.extent(0) * 4);
}

TYPED_TEST(NeighbourListTest, LatticePairsAtExactlyTheRadiusAreExcludedConsistently) {
  // Spacing equal to the radius: lattice neighbours sit exactly at r = radius and on cell faces.
  const Real dx = 0.25;
  const auto x = TestFixture::lattice(8, dx);
  TestFixture::expect_matches_brute_force(x, x, dx, SelfPairs::Include, 8);
  TestFixture::expect_matches_brute_force(x, x, dx * (1 + 1e-9), SelfPairs::Exclude, 8);
  TestFixture::expect_matches_brute_force(x, x, 2 * dx, SelfPairs::Exclude, 8);
}

TYPED_TEST(NeighbourListTest, QueriesExactlyOnCellFaces) {
  constexpr int Dim = TestFixture::D;
  using Mem = typename TestFixture::MS;
  const auto sources = spsph::test::random_points<Dim, Mem>(800, 0.0, 1.0, 8);
  const Real radius = 0.1;
  const auto grid = spsph::build_cell_grid(typename TestFixture::Exec(), sources, radius);
  // Targets placed exactly on the grid's cell faces (and corners).
  const int per_axis = Dim == 3 ? 6 : 12;
  std::size_t n = 1;
  for (int d = 0; d < Dim; ++d) n *= per_axis;
  typename TestFixture::Points targets("face_targets", n);
  auto h = Kokkos::create_mirror_view(targets);
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t rest = k;
    for (int d = 0; d < Dim; ++d) {
      h(k, d) = grid.origin[d] + static_cast<Real>(rest % per_axis) * grid.cell_size;
      rest /= per_axis;
    }
  }
  Kokkos::deep_copy(targets, h);
  TestFixture::expect_matches_brute_force(targets, sources, radius, SelfPairs::Include, 50);
}

TYPED_TEST(NeighbourListTest, AllParticlesInOneCell) {
  const auto x = spsph::test::random_points<TestFixture::D, typename TestFixture::MS>(300, 0.0, 0.05, 9);
  TestFixture::expect_matches_brute_force(x, x, 0.5, SelfPairs::Include, 300 * 300);
  TestFixture::expect_matches_brute_force(x, x, 0.5, SelfPairs::Exclude, 300 * 299);
}

TYPED_TEST(NeighbourListTest, EmptySets) {
  constexpr int Dim = TestFixture::D;
  using Mem = typename TestFixture::MS;
  const typename TestFixture::Points none("none", 0);
  const auto some = spsph::test::random_points<Dim, Mem>(50, 0.0, 1.0, 10);
  TestFixture::expect_matches_brute_force(none, some, 0.2, SelfPairs::Include);
  TestFixture::expect_matches_brute_force(some, none, 0.2, SelfPairs::Include);
  TestFixture::expect_matches_brute_force(none, none, 0.2, SelfPairs::Include);
  const auto list = spsph::find_neighbours(typename TestFixture::Exec(), some, none, 0.2);
  EXPECT_EQ(list.num_targets(), 50u);
  EXPECT_EQ(list.num_pairs(), 0u);
}

TYPED_TEST(NeighbourListTest, ParticlesThatLeftTheOriginalBox) {
  constexpr int Dim = TestFixture::D;
  using Mem = typename TestFixture::MS;
  auto x = spsph::test::random_points<Dim, Mem>(600, 0.0, 1.0, 12);
  TestFixture::expect_matches_brute_force(x, x, 0.15, SelfPairs::Include, 600);
  // Move a third of the particles far outside the first bounding box (a run-out), in a cluster so
  // that they still have neighbours, then rebuild: the grid must follow them.
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), x);
  for (std::size_t i = 0; i < h.extent(0); i += 3)
    for (int d = 0; d < Dim; ++d) h(i, d) = 25.0 + 0.2 * h(i, d);
  Kokkos::deep_copy(x, h);
  TestFixture::expect_matches_brute_force(x, x, 0.15, SelfPairs::Include, 600);
}

TYPED_TEST(NeighbourListTest, FarAwayQueriesFindNothingAndDoNotOverflow) {
  constexpr int Dim = TestFixture::D;
  using Mem = typename TestFixture::MS;
  const auto sources = spsph::test::random_points<Dim, Mem>(100, 0.0, 1.0, 13);
  const auto far_plus = spsph::test::random_points<Dim, Mem>(10, 1e15, 1.0, 14);
  const auto far_minus = spsph::test::random_points<Dim, Mem>(10, -1e15, 1.0, 15);
  TestFixture::expect_matches_brute_force(far_plus, sources, 0.3, SelfPairs::Include);
  TestFixture::expect_matches_brute_force(far_minus, sources, 0.3, SelfPairs::Include);
}

TYPED_TEST(NeighbourListTest, SmallerQueryRadiusThanTheGridWasBuiltFor) {
  constexpr int Dim = TestFixture::D;
  using Mem = typename TestFixture::MS;
  const auto x = spsph::test::random_points<Dim, Mem>(800, 0.0, 1.0, 16);
  const auto grid = spsph::build_cell_grid(typename TestFixture::Exec(), x, 0.2);
  const auto list = spsph::build_neighbour_list(typename TestFixture::Exec(), x, grid, 0.11);
  const auto expected =
      spsph::test::brute_force_neighbours(spsph::test::to_host(x), spsph::test::to_host(x), Dim, 0.11, false);
  EXPECT_EQ(spsph::test::sorted_neighbours(list), expected);
  EXPECT_THROW(spsph::build_neighbour_list(typename TestFixture::Exec(), x, grid, 0.5), std::invalid_argument);
}

TYPED_TEST(NeighbourListTest, UpdatingReusesStorageAndStaysExact) {
  constexpr int Dim = TestFixture::D;
  using Mem = typename TestFixture::MS;
  using ExecSpace = typename TestFixture::Exec;
  auto x = spsph::test::random_points<Dim, Mem>(700, 0.0, 1.0, 17);
  const Real radius = 0.12;
  spsph::NeighbourList<Mem> list;
  auto check = [&]() {
    const auto grid = spsph::build_cell_grid(ExecSpace(), x, radius);
    spsph::update_neighbour_list(ExecSpace(), list, x, grid, radius, SelfPairs::Exclude);
    const auto host = spsph::test::to_host(x);
    EXPECT_EQ(spsph::test::sorted_neighbours(list), spsph::test::brute_force_neighbours(host, host, Dim, radius, true));
    EXPECT_GE(list.capacity(), list.num_pairs());
    return list.num_pairs();
  };
  const std::size_t sparse = check();
  // Compress the set: many more pairs, the storage must grow.
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), x);
  for (std::size_t i = 0; i < h.extent(0); ++i)
    for (int d = 0; d < Dim; ++d) h(i, d) *= 0.5;
  Kokkos::deep_copy(x, h);
  const std::size_t dense = check();
  EXPECT_GT(dense, sparse);
  const std::size_t capacity = list.capacity();
  // Expand it again: fewer pairs, the storage is kept.
  for (std::size_t i = 0; i < h.extent(0); ++i)
    for (int d = 0; d < Dim; ++d) h(i, d) *= 2.0;
  Kokkos::deep_copy(x, h);
  EXPECT_EQ(check(), sparse);
  EXPECT_EQ(list.capacity(), capacity);
}

// The host's one-pass search and the count-and-fill search give the same list, entry for entry
// (the rows in the grid's visiting order), through storage reuse and growth as well; off the host
// only count-and-fill exists, and asking for blocks is refused.
TYPED_TEST(NeighbourListTest, BothSearchesGiveTheSameListInTheSameOrder) {
  constexpr int Dim = TestFixture::D;
  using Mem = typename TestFixture::MS;
  using ExecSpace = typename TestFixture::Exec;
  auto x = spsph::test::random_points<Dim, Mem>(997, 0.0, 1.0, 23);  // prime: uneven blocks
  auto sources = spsph::test::random_points<Dim, Mem>(600, -0.1, 1.2, 29);
  const Real radius = 0.13;
  spsph::NeighbourList<Mem> by_blocks, by_count;
  for (const Real squeeze : {1.0, 0.6, 1.0}) {  // the dense middle set makes both lists grow
    auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), x);
    for (std::size_t i = 0; i < h.extent(0); ++i)
      for (int d = 0; d < Dim; ++d) h(i, d) *= squeeze;
    auto xs = spsph::VectorField<Dim, Mem>("squeezed", h.extent(0));
    Kokkos::deep_copy(xs, h);
    for (const bool self : {true, false}) {
      const auto& binned = self ? xs : sources;
      const auto grid = spsph::build_cell_grid(ExecSpace(), binned, radius);
      const auto pairs = self ? SelfPairs::Exclude : SelfPairs::Include;
      spsph::update_neighbour_list(ExecSpace(), by_count, xs, grid, radius, pairs,
                                   spsph::NeighbourSearch::CountAndFill);
      if constexpr (spsph::runs_on_host<ExecSpace>()) {
        spsph::update_neighbour_list(ExecSpace(), by_blocks, xs, grid, radius, pairs, spsph::NeighbourSearch::Blocks);
      } else {
        spsph::update_neighbour_list(ExecSpace(), by_blocks, xs, grid, radius, pairs);
        EXPECT_THROW(spsph::update_neighbour_list(ExecSpace(), by_blocks, xs, grid, radius, pairs,
                                                  spsph::NeighbourSearch::Blocks),
                     std::invalid_argument);
      }
      ASSERT_EQ(by_blocks.num_pairs(), by_count.num_pairs());
      EXPECT_GT(by_count.num_pairs(), h.extent(0)) << "too sparse to mean anything";
      const auto offsets_a = spsph::test::to_host(by_blocks.offsets),
                 offsets_b = spsph::test::to_host(by_count.offsets);
      const auto entries_a = spsph::test::to_host(by_blocks.neighbours),
                 entries_b = spsph::test::to_host(by_count.neighbours);
      ASSERT_EQ(offsets_a.extent(0), offsets_b.extent(0));
      for (std::size_t i = 0; i < offsets_a.extent(0); ++i) ASSERT_EQ(offsets_a(i), offsets_b(i)) << "offset " << i;
      for (std::size_t k = 0; k < by_count.num_pairs(); ++k) ASSERT_EQ(entries_a(k), entries_b(k)) << "entry " << k;
    }
  }
}

// The blocked search for any number of blocks (1, 2, 7, 64: more blocks than threads, uneven
// blocks, blocks of one target) and for fewer targets than blocks, against count-and-fill.
TEST(NeighbourList, BlockedSearchIsCountAndFillForAnyBlockCount) {
  using Host = Kokkos::DefaultHostExecutionSpace;
  using Mem = Host::memory_space;
  for (const std::size_t n : {997ul, 5ul, 1ul, 0ul}) {
    const auto x = spsph::test::random_points<2, Mem>(n, 0.0, 1.0, 31);
    const Real radius = n > 10 ? 0.08 : 2.0;
    const auto grid = spsph::build_cell_grid(Host(), x, radius);
    spsph::NeighbourList<Mem> expected;
    spsph::update_neighbour_list(Host(), expected, x, grid, radius, SelfPairs::Exclude,
                                 spsph::NeighbourSearch::CountAndFill);
    for (const int blocks : {1, 2, 7, 64}) {
      spsph::NeighbourList<Mem> list;
      list.offsets = spsph::IndexField<Mem>("offsets", n + 1);
      spsph::detail::search_by_blocks(Host(), list, x, grid, radius * radius, true, blocks);
      ASSERT_EQ(list.num_pairs(), expected.num_pairs()) << n << " targets, " << blocks << " blocks";
      for (std::size_t i = 0; i <= n; ++i) ASSERT_EQ(list.offsets(i), expected.offsets(i)) << "offset " << i;
      for (std::size_t k = 0; k < expected.num_pairs(); ++k)
        ASSERT_EQ(list.neighbours(k), expected.neighbours(k)) << "entry " << k << ", " << blocks << " blocks";
    }
    if (n == 997) {
      EXPECT_GT(expected.num_pairs(), 4 * n) << "too sparse to mean anything";
    }
  }
}

TEST(NeighbourList, ExcludingSelfNeedsTheSameSet) {
  spsph::VectorField<2, Kokkos::HostSpace> a("a", 5), b("b", 5);
  const auto grid = spsph::build_cell_grid(Kokkos::DefaultHostExecutionSpace(), b, 1.0);
  EXPECT_THROW(spsph::build_neighbour_list(Kokkos::DefaultHostExecutionSpace(), a, grid, 1.0, SelfPairs::Exclude),
               std::invalid_argument);
}

}  // namespace
