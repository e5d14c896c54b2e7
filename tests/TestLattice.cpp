// Lattice generators: positions, Section 4.2.1 edge/corner volumes, face flags, validation, jitter.

#include "TestCommon.hpp"

#include <spsph/core/Lattice.hpp>

#include <cmath>

namespace {

using spsph::Real;

template <int D>
spsph::LatticeBlock<D> block(int n, Real dx, spsph::LatticePlacement placement) {
  spsph::LatticeBlock<D> b;
  for (int d = 0; d < D; ++d) {
    b.origin[d] = 0.25 * (d + 1);
    b.count[d] = n + d;  // different counts per axis
  }
  b.spacing = dx;
  b.density = 2000;
  b.placement = placement;
  return b;
}

template <class B>
class LatticeTest : public ::testing::Test {};
TYPED_TEST_SUITE(LatticeTest, spsph::test::BackendsAndDims, spsph::test::BackendName);

TYPED_TEST(LatticeTest, NodeCentredMassSumsToBlockMass) {
  constexpr int D = TypeParam::dim;
  const auto b = block<D>(5, 0.1, spsph::LatticePlacement::NodeCentred);
  const auto nodes = spsph::make_lattice_nodes<D, typename TypeParam::memory_space>(b);
  ASSERT_EQ(nodes.size(), b.size());
  const auto mass = spsph::test::to_host(nodes.mass);
  double total = 0;
  for (std::size_t i = 0; i < nodes.size(); ++i) total += mass(i);
  double volume = 1;
  for (int d = 0; d < D; ++d) volume *= (b.count[d] - 1) * b.spacing;  // faces pass through nodes
  EXPECT_NEAR(total, b.density * volume, 1e-12 * b.density * volume);
}

TYPED_TEST(LatticeTest, CellCentredNodesOwnFullCells) {
  constexpr int D = TypeParam::dim;
  const auto b = block<D>(4, 0.04, spsph::LatticePlacement::CellCentred);
  const auto nodes = spsph::make_lattice_nodes<D, typename TypeParam::memory_space>(b);
  const auto mass = spsph::test::to_host(nodes.mass);
  const auto x = spsph::test::to_host(nodes.position);
  const Real full = b.density * std::pow(b.spacing, D);
  for (std::size_t i = 0; i < nodes.size(); ++i) EXPECT_DOUBLE_EQ(mass(i), full);
  for (int d = 0; d < D; ++d) EXPECT_DOUBLE_EQ(x(0, d), b.origin[d] + 0.5 * b.spacing);
}

TYPED_TEST(LatticeTest, FaceFlagsAndPositions) {
  constexpr int D = TypeParam::dim;
  const auto b = block<D>(3, 0.5, spsph::LatticePlacement::NodeCentred);
  const auto nodes = spsph::make_lattice_nodes<D, typename TypeParam::memory_space>(b);
  const auto x = spsph::test::to_host(nodes.position);
  const auto flags = spsph::test::to_host(nodes.flags);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    for (int d = 0; d < D; ++d) {
      const Real lo = b.origin[d], hi = b.origin[d] + (b.count[d] - 1) * b.spacing;
      EXPECT_EQ((flags(i) & spsph::node_flags::face_min(d)) != 0, x(i, d) == lo);
      EXPECT_EQ((flags(i) & spsph::node_flags::face_max(d)) != 0, std::abs(x(i, d) - hi) < 1e-12);
    }
  }
  // x index fastest.
  EXPECT_DOUBLE_EQ(x(1, 0) - x(0, 0), b.spacing);
}

TEST(Lattice, EdgeAndCornerMassesFollowSection421In2D) {
  spsph::LatticeBlock<2> b;
  b.count = {4, 3};
  b.spacing = 0.5;
  b.density = 1800;
  const auto nodes = spsph::make_lattice_nodes<2, Kokkos::HostSpace>(b);
  const Real interior = 1800 * 0.25;  // Eq. (4.21)-(4.22): m = dx^2 rho
  auto m = [&](int ix, int iy) { return nodes.mass(ix + 4 * iy); };
  EXPECT_DOUBLE_EQ(m(1, 1), interior);
  EXPECT_DOUBLE_EQ(m(2, 1), interior);
  EXPECT_DOUBLE_EQ(m(0, 1), interior / 2);  // edge
  EXPECT_DOUBLE_EQ(m(1, 0), interior / 2);
  EXPECT_DOUBLE_EQ(m(3, 2), interior / 4);  // corner
  EXPECT_DOUBLE_EQ(m(0, 0), interior / 4);
  b.face_volume_fractions = false;
  const auto uniform = spsph::make_lattice_nodes<2, Kokkos::HostSpace>(b);
  EXPECT_DOUBLE_EQ(uniform.mass(0), interior);
}

TEST(Lattice, ThreeDimensionalCornerGetsAnEighth) {
  spsph::LatticeBlock<3> b;
  b.count = {3, 3, 3};
  b.spacing = 1;
  b.density = 1;
  const auto nodes = spsph::make_lattice_nodes<3, Kokkos::HostSpace>(b);
  EXPECT_DOUBLE_EQ(nodes.mass(0), 0.125);
  EXPECT_DOUBLE_EQ(nodes.mass(1), 0.25);
  EXPECT_DOUBLE_EQ(nodes.mass(13), 1.0);  // the centre
}

TEST(Lattice, RejectsImpossibleBlocksWithClearMessages) {
  spsph::LatticeBlock<2> b;
  b.count = {3, 3};
  b.spacing = 0;
  b.density = 1000;
  try {
    spsph::make_lattice_nodes<2, Kokkos::HostSpace>(b);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("spacing"), std::string::npos);
  }
  b.spacing = 0.1;
  b.count = {3, 0};
  try {
    spsph::make_lattice_nodes<2, Kokkos::HostSpace>(b);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("axis 1"), std::string::npos);
  }
  b.count = {3, 3};
  b.density = -1;
  EXPECT_THROW((spsph::make_lattice_nodes<2, Kokkos::HostSpace>(b)), std::invalid_argument);
}

TEST(Lattice, JitterIsBoundedAndDeterministic) {
  spsph::LatticeBlock<2> b;
  b.count = {10, 10};
  b.spacing = 1;
  b.density = 1;
  auto a = spsph::make_lattice_nodes<2, Kokkos::HostSpace>(b);
  auto c = spsph::make_lattice_nodes<2, Kokkos::HostSpace>(b);
  const auto ref = spsph::make_lattice_nodes<2, Kokkos::HostSpace>(b);
  spsph::jitter_positions(a.position, 0.1, 7);
  spsph::jitter_positions(c.position, 0.1, 7);
  double max_shift = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int d = 0; d < 2; ++d) {
      EXPECT_EQ(a.position(i, d), c.position(i, d));
      max_shift = std::max(max_shift, std::abs(a.position(i, d) - ref.position(i, d)));
    }
  EXPECT_LE(max_shift, 0.1);
  EXPECT_GT(max_shift, 0.05);
}

}  // namespace
