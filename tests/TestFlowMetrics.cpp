// Run-out metrics of core/FlowMetrics.hpp on synthetic particle sets with known answers, and the
// run-out a run reports (solver's FlowTracker) at the start of a collapse.

#include "BundledCaseRun.hpp"

#include <spsph/core/FlowMetrics.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace {

std::vector<double> block(int nx, int ny, double dx, double jitter = 0, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  std::vector<double> xy;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      xy.push_back((i + 0.5) * dx + u(rng) * dx);
      xy.push_back((j + 0.5) * dx + u(rng) * dx);
    }
  return xy;
}

TEST(FlowMetrics, FreeSurfaceProfileIsTheTopNodePerBin) {
  const double dx = 0.1;
  auto xy = block(10, 5, dx);
  xy.push_back(0.35), xy.push_back(0.9);  // one node higher in bin 3
  const auto p = spsph::free_surface_profile(xy, dx);
  ASSERT_EQ(p.height.size(), 10u);
  EXPECT_NEAR(p.x0, 0.0, 1e-12);
  for (std::size_t b = 0; b < p.height.size(); ++b) EXPECT_NEAR(p.height[b], b == 3 ? 0.9 : 0.45, 1e-12);
}

TEST(FlowMetrics, FrontIgnoresDetachedNodes) {
  const double dx = 0.1;
  auto xy = block(10, 5, dx);
  EXPECT_NEAR(spsph::front_position(xy, 2 * dx), 0.95, 1e-12);
  xy.push_back(3.0), xy.push_back(0.05);  // a lone node flung ahead
  EXPECT_NEAR(spsph::front_position(xy, 2 * dx), 0.95, 1e-12);
}

TEST(FlowMetrics, IntactBlocksHaveNoInteriorGaps) {
  const double dx = 0.08;
  EXPECT_EQ(spsph::count_interior_gaps(block(50, 25, dx), 2 * dx, 2.5 * dx), 0);
  EXPECT_EQ(spsph::count_interior_gaps(block(50, 25, dx, 0.3, 7), 2 * dx, 2.5 * dx), 0);  // disordered
  // A sloping free surface (a heap) is not a fracture either.
  std::vector<double> heap;
  for (int j = 0; j < 25; ++j)
    for (int i = 0; i < 60 - 2 * j; ++i) heap.push_back((i + 0.5) * dx), heap.push_back((j + 0.5) * dx);
  EXPECT_EQ(spsph::count_interior_gaps(heap, 2 * dx, 2.5 * dx), 0);
}

TEST(FlowMetrics, CracksAndNotchesAreCounted) {
  const double dx = 0.08;
  // A vertical crack 3 dx wide, from the top down to mid-height: every row band it crosses has one gap.
  std::vector<double> cracked;
  const auto xy = block(50, 24, dx);
  for (std::size_t i = 0; i < xy.size() / 2; ++i) {
    const double x = xy[2 * i], y = xy[2 * i + 1];
    if (x > 2.0 && x < 2.0 + 3 * dx && y > 12 * dx) continue;
    cracked.push_back(x), cracked.push_back(y);
  }
  EXPECT_NEAR(spsph::count_interior_gaps(cracked, 2 * dx, 2.5 * dx), 6, 1);  // 12 rows above mid-height / 2
  // A horizontal crack is found by the column bands.
  std::vector<double> split;
  for (std::size_t i = 0; i < xy.size() / 2; ++i) {
    const double y = xy[2 * i + 1];
    split.push_back(xy[2 * i]), split.push_back(y > 12 * dx ? y + 3 * dx : y);
  }
  EXPECT_NEAR(spsph::count_interior_gaps(split, 2 * dx, 2.5 * dx), 25, 1);  // 50 columns / 2
}

TEST(FlowMetrics, ClumpedNodesArePairsCloserThanHalfDx) {
  const double dx = 0.08;
  auto xy = block(20, 10, dx, 0.2, 3);  // disorder of +-0.2 dx keeps every pair >= 0.6 dx apart
  EXPECT_EQ(spsph::count_clumped_nodes(xy, 0.5 * dx), 0);
  xy[2 * 55] = xy[2 * 56] - 0.3 * dx, xy[2 * 55 + 1] = xy[2 * 56 + 1];  // node 55 joins node 56
  EXPECT_EQ(spsph::count_clumped_nodes(xy, 0.5 * dx), 2);
}

// summary.json's "runout" is the front's advance from where it started (thesis Section 5.5: the
// run-out of the collapsing block), not its position: 0.02 s into the coarse cohesive collapse the
// 4 m block's front has moved about g t^2 / 2 = 2 mm. A short run of the bundled case, 200 steps.
TEST(FlowMetrics, RunoutIsTheFrontsAdvanceFromItsStart) {
  const auto run = spsph::test::run_bundled("collapse_cohesive_coarse", {"time.end_time=0.02"}, "runout_start");
  const double front = spsph::test::metric(run.result.summary, "front_x");
  const double runout = spsph::test::metric(run.result.summary, "runout");
  EXPECT_NEAR(front, 4.0, 0.1);  // the block's right-hand face
  EXPECT_GE(runout, 0.0);
  EXPECT_LT(runout, 0.01);
}

}  // namespace
