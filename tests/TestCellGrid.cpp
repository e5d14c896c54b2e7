// Cell grid (neighbour binning): every particle binned once, in the right cell, slices sorted;
// degenerate sets (empty, one point, all in one cell, very spread out).

#include "TestCommon.hpp"

#include <spsph/kernels/CellGrid.hpp>

#include <cmath>
#include <vector>

namespace {

using spsph::Real;

template <int D, class Grid, class HostX>
void expect_valid_binning(const Grid& grid, const HostX& x) {
  const std::size_t n = x.extent(0);
  const auto offsets = spsph::test::to_host(grid.cell_offsets);
  const auto sorted = spsph::test::to_host(grid.sorted);
  const auto cell_of = spsph::test::to_host(grid.particle_cell);
  ASSERT_EQ(offsets.extent(0), static_cast<std::size_t>(grid.num_cells() + 1));
  EXPECT_EQ(offsets(0), 0);
  EXPECT_EQ(static_cast<std::size_t>(offsets(grid.num_cells())), n);
  EXPECT_GE(grid.cell_size, 0.0);
  std::vector<int> seen(n, 0);
  for (int c = 0; c < grid.num_cells(); ++c) {
    ASSERT_LE(offsets(c), offsets(c + 1));
    for (int k = offsets(c); k < offsets(c + 1); ++k) {
      const int i = sorted(k);
      ASSERT_GE(i, 0);
      ASSERT_LT(static_cast<std::size_t>(i), n);
      ++seen[i];
      EXPECT_EQ(cell_of(i), c);
      if (k > offsets(c)) {
        EXPECT_LT(sorted(k - 1), i) << "cell slice not in ascending order";
      }
      // The particle really lies in cell c (coordinates recomputed independently).
      int rest = c;
      for (int d = 0; d < D; ++d) {
        const int cd = rest % grid.cells[d];
        rest /= grid.cells[d];
        const Real lo = grid.origin[d] + cd * grid.cell_size;
        EXPECT_GE(x(i, d), lo - 1e-12 * grid.cell_size);
        if (cd < grid.cells[d] - 1) {
          EXPECT_LT(x(i, d), lo + grid.cell_size * (1 + 1e-12));
        }
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(seen[i], 1) << "particle " << i;
}

template <class B>
class CellGridTest : public ::testing::Test {};
TYPED_TEST_SUITE(CellGridTest, spsph::test::BackendsAndDims, spsph::test::BackendName);

TYPED_TEST(CellGridTest, BinsRandomParticlesExactlyOnce) {
  constexpr int D = TypeParam::dim;
  using MS = typename TypeParam::memory_space;
  const auto x = spsph::test::random_points<D, MS>(3000, -1.0, 2.0, 11);
  const auto grid = spsph::build_cell_grid(typename TypeParam::exec_space(), x, 0.15);
  EXPECT_GE(grid.cell_size, 0.15);
  expect_valid_binning<D>(grid, spsph::test::to_host(x));
  for (int d = 0; d < D; ++d) EXPECT_EQ(grid.cells[d], static_cast<int>(std::floor(2.0 / grid.cell_size)) + 1);
}

TYPED_TEST(CellGridTest, EmptySetGivesOneEmptyCell) {
  constexpr int D = TypeParam::dim;
  using MS = typename TypeParam::memory_space;
  spsph::VectorField<D, MS> x("empty", 0);
  const auto grid = spsph::build_cell_grid(typename TypeParam::exec_space(), x, 1.0);
  EXPECT_EQ(grid.num_cells(), 1);
  expect_valid_binning<D>(grid, spsph::test::to_host(x));
}

TYPED_TEST(CellGridTest, CoincidentParticlesShareOneCell) {
  constexpr int D = TypeParam::dim;
  using MS = typename TypeParam::memory_space;
  const auto x = spsph::test::random_points<D, MS>(500, 3.0, 0.0, 1);  // all at (3, 3, 3)
  const auto grid = spsph::build_cell_grid(typename TypeParam::exec_space(), x, 0.1);
  EXPECT_EQ(grid.num_cells(), 1);
  expect_valid_binning<D>(grid, spsph::test::to_host(x));
}

TYPED_TEST(CellGridTest, VerySpreadSetGetsCoarserCellsNotAHugeGrid) {
  constexpr int D = TypeParam::dim;
  using MS = typename TypeParam::memory_space;
  const auto x = spsph::test::random_points<D, MS>(100, 0.0, 1e6, 5);
  const auto grid = spsph::build_cell_grid(typename TypeParam::exec_space(), x, 1e-3);
  EXPECT_LE(grid.num_cells(), spsph::max_grid_cells(100));
  EXPECT_GE(grid.cell_size, 1e-3);
  expect_valid_binning<D>(grid, spsph::test::to_host(x));
}

TEST(CellGrid, RejectsNonPositiveRadius) {
  spsph::VectorField<2, Kokkos::HostSpace> x("x", 4);
  EXPECT_THROW(spsph::build_cell_grid(Kokkos::DefaultHostExecutionSpace(), x, 0.0), std::invalid_argument);
  EXPECT_THROW(spsph::build_cell_grid(Kokkos::DefaultHostExecutionSpace(), x, -1.0), std::invalid_argument);
}

// A diverged state can leave finite positions whose span overflows (found by the fuzz test: a
// water tank with c0 = 1e-9 m/s); the grid refuses them instead of searching a cell size forever.
TEST(CellGrid, RejectsASpanThatOverflows) {
  spsph::VectorField<2, Kokkos::HostSpace> x("x", 2);
  x(0, 0) = -1e308, x(0, 1) = 0;
  x(1, 0) = 1e308, x(1, 1) = 0;
  EXPECT_THROW(spsph::build_cell_grid(Kokkos::DefaultHostExecutionSpace(), x, 0.1), std::domain_error);
}

TEST(CellGrid, SliceSortHandlesLongAndShortRuns) {
  for (const int n : {0, 1, 2, 31, 32, 33, 1000}) {
    Kokkos::View<int*, Kokkos::HostSpace> v("v", n + 2);
    spsph::test::Random rng(n);
    for (int k = 0; k < n + 2; ++k) v(k) = static_cast<int>(rng.uniform() * 100);
    const int first = v(0), last = v(n + 1);
    spsph::detail::sort_slice(v, 1, n + 1);
    for (int k = 2; k < n + 1; ++k) EXPECT_LE(v(k - 1), v(k));
    EXPECT_EQ(v(0), first);  // outside the slice untouched
    EXPECT_EQ(v(n + 1), last);
  }
}

}  // namespace
