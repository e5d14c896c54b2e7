// Dummy-node walls (core/WallGeometry.hpp): where the dummy nodes go, their wall distances, and
// the velocity mirror of Eq. (4.63).

#include <spsph/core/WallGeometry.hpp>
#include <spsph/kernels/DummyWallTerms.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/RepulsiveWallForce.hpp>
#include <spsph/solver/DummyWalls.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

namespace {

using spsph::Real;
using spsph::WallSegment;

std::vector<WallSegment> wall_and_floor() {  // left wall x = 0 (up to 2.5 m), floor y = 0 (to 6 m)
  return spsph::wall_segments({{{0.0, 2.5}, {0.0, 0.0}, {6.0, 0.0}}});
}

TEST(WallGeometry, SignedDistanceIsNegativeBehindTheWallsOnly) {
  const auto walls = wall_and_floor();
  EXPECT_NEAR(spsph::signed_distance_to_walls(walls, 1.0, 0.3), 0.3, 1e-14);     // above the floor
  EXPECT_NEAR(spsph::signed_distance_to_walls(walls, 0.2, 1.0), 0.2, 1e-14);     // right of the wall
  EXPECT_NEAR(spsph::signed_distance_to_walls(walls, 1.0, -0.3), -0.3, 1e-14);   // below the floor
  EXPECT_NEAR(spsph::signed_distance_to_walls(walls, -0.2, 1.0), -0.2, 1e-14);   // behind the wall
  EXPECT_NEAR(spsph::signed_distance_to_walls(walls, -0.3, -0.4), -0.5, 1e-14);  // behind the corner
  EXPECT_GT(spsph::signed_distance_to_walls(walls, 0.1, 0.1), 0);                // in the corner
}

TEST(WallGeometry, CellCentredLatticeGetsThreeLayersStartingDxBehindTheOutermostNodes) {
  const Real dx = 0.1;
  // Nodes of a cell-centred block from the origin sit at (i + 1/2) dx: dummies at -dx/2, -3dx/2, -5dx/2.
  const auto d = spsph::make_dummy_nodes(wall_and_floor(), dx, 3, {dx / 2, dx / 2}, 1850.0);
  ASSERT_GT(d.size(), 0u);
  std::map<long, int> floor_rows;  // row index below the floor -> count (for 0 < x < 6)
  for (std::size_t k = 0; k < d.size(); ++k) {
    const Real x = d.position(k, 0), y = d.position(k, 1);
    EXPECT_LT(spsph::signed_distance_to_walls(wall_and_floor(), x, y), 0) << "dummy on the material side";
    EXPECT_LE(d.wall_distance(k), 3 * dx + 1e-12);
    EXPECT_NEAR(d.mass(k), 1850.0 * dx * dx, 1e-9);
    EXPECT_EQ(d.density(k), 1850.0);
    if (x > 0 && x < 6 && y < 0) {
      ++floor_rows[std::lround(-y / dx - 0.5)];
      EXPECT_NEAR(d.wall_distance(k), -y, 1e-12);
    }
  }
  ASSERT_EQ(floor_rows.size(), 3u);
  for (const auto& [row, count] : floor_rows) EXPECT_EQ(count, 60) << "row " << row;
  EXPECT_EQ(floor_rows.begin()->first, 0);  // first layer at dx/2 below the floor = dx below the nodes
  // The corner behind (x < 0, y < 0) is filled within 3 dx of the corner point: every dummy there
  // lies within 3 dx, and all lattice points within 2.4 dx (a kernel support at h = 1.2 dx) exist.
  int corner = 0;
  for (std::size_t k = 0; k < d.size(); ++k)
    if (d.position(k, 0) < 0 && d.position(k, 1) < 0) {
      ++corner;
      EXPECT_LE(std::hypot(d.position(k, 0), d.position(k, 1)), 3 * dx + 1e-12);
    }
  int expected = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (std::hypot((i + 0.5) * dx, (j + 0.5) * dx) <= 3 * dx) ++expected;
  EXPECT_EQ(corner, expected);
}

TEST(WallGeometry, NodeCentredLatticeLayersSitAtOneTwoThreeDx) {
  const Real dx = 0.1;
  const auto floor = spsph::wall_segments({{{0.0, 0.0}, {1.0, 0.0}}});
  const auto d = spsph::make_dummy_nodes(floor, dx, 3, {0.0, 0.0}, 1000.0);
  std::map<long, int> rows;
  for (std::size_t k = 0; k < d.size(); ++k) ++rows[std::lround(d.position(k, 1) / dx)];
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows.count(-1) + rows.count(-2) + rows.count(-3), 3u);
  EXPECT_EQ(rows.count(0), 0u);  // nodes on the wall are material, not dummies
}

/// The dummy lattice by the definition, scanning every lattice point of the walls' bounding box.
std::vector<std::array<Real, 3>> dummies_by_full_scan(const std::vector<WallSegment>& walls, Real dx, int layers,
                                                      const std::array<Real, 2>& origin) {
  Real lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (const auto& s : walls) {
    lo[0] = std::min({lo[0], s.ax, s.bx}), hi[0] = std::max({hi[0], s.ax, s.bx});
    lo[1] = std::min({lo[1], s.ay, s.by}), hi[1] = std::max({hi[1], s.ay, s.by});
  }
  const Real reach = layers * dx, tol = 1e-9 * dx;
  std::vector<std::array<Real, 3>> out;
  for (long j = static_cast<long>(std::floor((lo[1] - reach - origin[1]) / dx)) - 1;
       j <= static_cast<long>(std::ceil((hi[1] + reach - origin[1]) / dx)) + 1; ++j)
    for (long i = static_cast<long>(std::floor((lo[0] - reach - origin[0]) / dx)) - 1;
         i <= static_cast<long>(std::ceil((hi[0] + reach - origin[0]) / dx)) + 1; ++i) {
      const Real x = origin[0] + static_cast<Real>(i) * dx, y = origin[1] + static_cast<Real>(j) * dx;
      const Real sd = spsph::signed_distance_to_walls(walls, x, y);
      if (sd < -tol && -sd <= reach + tol) out.push_back({x, y, -sd});
    }
  return out;
}

// make_dummy_nodes scans only the lattice columns near each segment, row by row (a long slanted
// wall's bounding box would take hours): the same dummies, in the same order, as the full scan.
TEST(WallGeometry, DummyLatticeEqualsTheFullScanOfTheBoundingBox) {
  const std::vector<std::vector<std::array<Real, 2>>> polylines = {
      {{0.0, 2.5}, {0.0, 0.0}, {12.0, 0.0}},                   // wall and floor
      {{0.0, 3.0}, {1.0, 1.2}, {4.3, 0.7}, {7.0, -1.1}},       // a slanted, bent slope profile
      {{5.0, 0.0}, {5.0, 4.0}, {-1.0, 4.0}},                   // a concave box corner, material inside
      {{0.0, 0.0}, {0.37, 2.9}},                               // steep, off the lattice
      {{-2.0, 1.0}, {3.0, 1.0000001}, {3.0, 1.2}, {2.9, 1.2}}  // nearly flat, then short pieces
  };
  for (const auto& polyline : polylines)
    for (const int layers : {1, 3})
      for (const Real dx : {0.08, 0.1333}) {
        const std::array<Real, 2> origin{0.5 * dx, 0.25 * dx};
        const auto walls = spsph::wall_segments({polyline});
        const auto expected = dummies_by_full_scan(walls, dx, layers, origin);
        const auto d = spsph::make_dummy_nodes(walls, dx, layers, origin, 1000.0);
        ASSERT_EQ(d.size(), expected.size()) << "layers " << layers << ", dx " << dx;
        ASSERT_GT(d.size(), 0u);
        for (std::size_t k = 0; k < d.size(); ++k) {
          ASSERT_EQ(d.position(k, 0), expected[k][0]) << k;
          ASSERT_EQ(d.position(k, 1), expected[k][1]) << k;
          ASSERT_EQ(d.wall_distance(k), expected[k][2]) << k;
        }
      }
}

TEST(WallGeometry, DegeneratePolylinesAreRejected) {
  EXPECT_THROW(spsph::wall_segments({{{0.0, 0.0}}}), std::invalid_argument);
  EXPECT_THROW(spsph::wall_segments({{{0.0, 0.0}, {0.0, 0.0}}}), std::invalid_argument);
  EXPECT_THROW(spsph::make_dummy_nodes(wall_and_floor(), 0.0, 3, {0, 0}, 1.0), std::invalid_argument);
}

TEST(WallGeometry, DummyVelocityMirrorFollowsEq463) {
  // beta = min(beta_max, 1 + d_B / d_A); u_B = (1 - beta) u_A.
  EXPECT_DOUBLE_EQ(spsph::dummy_velocity_factor(1.0, 0.25, 1.5), 1 - 1.25);
  EXPECT_DOUBLE_EQ(spsph::dummy_velocity_factor(0.1, 0.25, 1.5), 1 - 1.5);  // capped
  EXPECT_DOUBLE_EQ(spsph::dummy_velocity_factor(0.0, 0.25, 2.0), 1 - 2.0);  // particle on the wall
  // Linear extrapolation through the wall: a shear flow u = y (wall at y = 0) mirrors exactly
  // while uncapped: u_B = -d_B when u_A = d_A.
  EXPECT_NEAR(spsph::dummy_velocity_factor(0.5, 0.3, 10.0) * 0.5, -0.3, 1e-15);
}

// sigma_B of a dummy (DummyWallPairs::dummy_stress, Eq. (4.64)): sigma_A on a no-slip wall; on a
// free-slip wall its mirror image across the wall, which keeps the normal traction n.sigma.n and the
// tangential normal stress t.sigma.t and flips the shear t.sigma.n, so the pair has no shear traction.
TEST(WallGeometry, FreeSlipDummyStressIsTheMirrorImageOfTheParticleStress) {
  using HS = Kokkos::HostSpace;
  spsph::DummyWallPairs<2, HS> walls;
  walls.dummy_normal = spsph::VectorField<2, HS>("n", 2);
  walls.dummy_slip = spsph::ScalarField<HS>("slip", 2);
  const Real n[2] = {0.6, 0.8}, t[2] = {-0.8, 0.6};  // an oblique wall
  for (int b = 0; b < 2; ++b)
    for (int d = 0; d < 2; ++d) walls.dummy_normal(b, d) = n[d];
  walls.dummy_slip(0) = 0;  // no-slip
  walls.dummy_slip(1) = 1;  // free slip
  const Real si[2][2] = {{-3.0, 1.5}, {1.5, -7.0}};
  const auto project = [](const Real(&s)[2][2], const Real* a, const Real* c) {
    Real v = 0;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) v += a[i] * s[i][j] * c[j];
    return v;
  };
  Real sb[2][2];
  walls.dummy_stress(0, si, sb);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) EXPECT_EQ(sb[i][j], si[i][j]);
  walls.dummy_stress(1, si, sb);
  EXPECT_NEAR(project(sb, n, n), project(si, n, n), 1e-14);
  EXPECT_NEAR(project(sb, t, t), project(si, t, t), 1e-14);
  EXPECT_NEAR(project(sb, t, n), -project(si, t, n), 1e-14);
  EXPECT_GT(std::abs(project(si, t, n)), 1.0);  // the shear is there to be flipped
  EXPECT_NEAR(sb[0][1], sb[1][0], 1e-14);
}

TEST(RepulsiveWallForce, ShapeIsContinuousAndVanishesBeyondReach) {
  // f(gamma), Eq. (4.69): 2/3 up to 2/3, then 2g - 1.5g^2 (= 2/3 at 2/3, 1/2 at 1), 0.5 (2 - g)^2.
  EXPECT_DOUBLE_EQ(spsph::repulsive_force_shape(0.3), 2.0 / 3);
  EXPECT_NEAR(spsph::repulsive_force_shape(2.0 / 3 + 1e-12), 2.0 / 3, 1e-9);
  EXPECT_NEAR(spsph::repulsive_force_shape(1.0), 0.5, 1e-15);
  EXPECT_NEAR(spsph::repulsive_force_shape(1.0 + 1e-12), 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(spsph::repulsive_force_shape(2.0), 0.0);
  const Real dx = 0.04, h = 1.2 * dx, c = 600;
  // Eq. (4.66)-(4.67): 0.01 c^2 chi f / r^2, chi = 1 - r / 1.5 dx; zero at and beyond 1.5 dx.
  const Real r = 0.5 * dx;
  EXPECT_NEAR(spsph::repulsive_force_factor(r, c, dx, h),
              0.01 * c * c * (1 - r / (1.5 * dx)) * spsph::repulsive_force_shape(r / (0.75 * h)) / (r * r), 1e-9);
  EXPECT_EQ(spsph::repulsive_force_factor(1.5 * dx, c, dx, h), 0.0);
  EXPECT_EQ(spsph::repulsive_force_factor(0.0, c, dx, h), 0.0);
}

TEST(RepulsiveWallForce, BoundaryParticlesAreHalfDxApartAndPushNodesAway) {
  const Real dx = 0.1;
  const auto walls = wall_and_floor();  // 2.5 m + 6 m of wall
  const auto points = spsph::make_boundary_particles(walls, dx / 2);
  EXPECT_EQ(points.size(), 50u + 120u + 1u);  // corner shared once
  using Exec = spsph::DefaultExecSpace;
  using MS = Exec::memory_space;
  spsph::VectorField<2, MS> node("node", 1), boundary("boundary", points.size()), acc("acc", 1);
  auto hn = Kokkos::create_mirror_view(node);
  hn(0, 0) = 1.02, hn(0, 1) = 0.06;  // 0.6 dx above the floor
  Kokkos::deep_copy(node, hn);
  auto hb = Kokkos::create_mirror_view(boundary);
  for (std::size_t k = 0; k < points.size(); ++k) hb(k, 0) = points[k][0], hb(k, 1) = points[k][1];
  Kokkos::deep_copy(boundary, hb);
  const auto list = spsph::find_neighbours(Exec(), node, boundary, 1.5 * dx);
  spsph::add_repulsive_wall_force(Exec(), list, node, boundary, 600.0, dx, 1.2 * dx, acc);
  const auto ha = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), acc);
  EXPECT_GT(ha(0, 1), 0) << "the floor must push the node up";
  EXPECT_LT(std::abs(ha(0, 0)), 0.1 * ha(0, 1)) << "mostly normal to the floor";
}

// The walls of a run with wall.repulsive_force (DummyWalls::enable_repulsive_force) put their
// boundary particles dx/2 apart (Section 4.4): each one's nearest neighbour is dx/2 away.
TEST(RepulsiveWallForce, TheSolversWallsPlaceTheirBoundaryParticlesHalfDxApart) {
  const Real dx = 0.1;
  using Exec = spsph::DefaultExecSpace;
  using MS = Exec::memory_space;
  const auto walls = wall_and_floor();
  spsph::DummyWalls<2, MS> solver_walls(Exec(), walls, spsph::make_dummy_nodes(walls, dx, 3, {dx / 2, dx / 2}, 1850.0),
                                        1.5, 0.3);
  solver_walls.enable_repulsive_force(Exec(), walls, 600.0, dx, 1.2 * dx);
  ASSERT_TRUE(solver_walls.repulsive_force());
  const auto p = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), solver_walls.boundary_particles());
  EXPECT_EQ(p.extent(0), 50u + 120u + 1u);  // 2.5 m + 6 m of wall, the corner once
  for (std::size_t k = 0; k < p.extent(0); ++k) {
    double nearest = 1e9;
    for (std::size_t l = 0; l < p.extent(0); ++l)
      if (l != k) nearest = std::min(nearest, std::hypot(p(k, 0) - p(l, 0), p(k, 1) - p(l, 1)));
    ASSERT_NEAR(nearest, dx / 2, 1e-12) << "boundary particle " << k;
  }
}

}  // namespace
