// Stress-point layouts of Stress-Particle SPH (Section 4.8.4): inside-approach configurations
// SP1/SP2/SP3/SP2Reflected/SP4 (Sections 4.8.4, 5.4), outside-approach configurations IA-IID
// (Eq. (4.138), Figure 6.1), the Section 4.8.4 equivalence of IIB and SP2, and the mass rules
// (Eq. (4.139)).

#include "TestCommon.hpp"

#include <spsph/core/Lattice.hpp>
#include <spsph/core/StressPointLayout.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace {

using spsph::InsideConfiguration;
using spsph::OutsideConfiguration;
using spsph::Real;
using Space = spsph::DefaultMemorySpace;
using Host = Kokkos::HostSpace;

const std::vector<InsideConfiguration> all_inside = {InsideConfiguration::SP1, InsideConfiguration::SP2,
                                                     InsideConfiguration::SP3, InsideConfiguration::SP2Reflected,
                                                     InsideConfiguration::SP4};
const std::vector<OutsideConfiguration> all_outside = {
    OutsideConfiguration::IA,  OutsideConfiguration::IB,  OutsideConfiguration::IIA, OutsideConfiguration::IIB,
    OutsideConfiguration::IIC, OutsideConfiguration::IID, OutsideConfiguration::IIIA};

spsph::LatticeBlock<2> block2(int nx, int ny, Real dx, Real x0 = 0.0, Real y0 = 0.0) {
  spsph::LatticeBlock<2> b;
  b.origin[0] = x0;
  b.origin[1] = y0;
  b.count[0] = nx;
  b.count[1] = ny;
  b.spacing = dx;
  b.density = 1850;
  return b;
}

using Point = std::array<Real, 2>;

template <class SP>
std::vector<Point> positions2(const SP& sp) {
  const auto x = spsph::test::to_host(sp.position);
  std::vector<Point> out(sp.size());
  for (std::size_t i = 0; i < sp.size(); ++i) out[i] = {x(i, 0), x(i, 1)};
  return out;
}

// Sorted on a 1e-9 m grid, so that round-off in the last bits cannot reorder equal points.
std::vector<Point> sorted(std::vector<Point> p) {
  auto key = [](const Point& a) { return std::make_pair(std::llround(a[0] * 1e9), std::llround(a[1] * 1e9)); };
  std::sort(p.begin(), p.end(), [&](const Point& a, const Point& b) { return key(a) < key(b); });
  return p;
}

void expect_same_sets(const std::vector<Point>& a, const std::vector<Point>& b, Real tol) {
  ASSERT_EQ(a.size(), b.size());
  const auto sa = sorted(a), sb = sorted(b);
  for (std::size_t i = 0; i < sa.size(); ++i) {
    EXPECT_NEAR(sa[i][0], sb[i][0], tol) << "point " << i;
    EXPECT_NEAR(sa[i][1], sb[i][1], tol) << "point " << i;
  }
}

template <class View>
Real host_sum(const View& v) {
  const auto h = spsph::test::to_host(v);
  Real s = 0;
  for (std::size_t i = 0; i < h.extent(0); ++i) s += h(i);
  return s;
}

// ---------------------------------------------------------------------------------------------
// Counts and names

TEST(StressPointLayout, PointsPerQuadAndPerNode) {
  EXPECT_EQ(spsph::stress_points_per_quad(InsideConfiguration::SP1), 1);
  EXPECT_EQ(spsph::stress_points_per_quad(InsideConfiguration::SP2), 2);
  EXPECT_EQ(spsph::stress_points_per_quad(InsideConfiguration::SP3), 3);
  EXPECT_EQ(spsph::stress_points_per_quad(InsideConfiguration::SP2Reflected), 2);
  EXPECT_EQ(spsph::stress_points_per_quad(InsideConfiguration::SP4), 4);
  EXPECT_EQ(spsph::stress_points_per_node(OutsideConfiguration::IA), 1);
  EXPECT_EQ(spsph::stress_points_per_node(OutsideConfiguration::IB), 1);
  for (auto c :
       {OutsideConfiguration::IIA, OutsideConfiguration::IIB, OutsideConfiguration::IIC, OutsideConfiguration::IID})
    EXPECT_EQ(spsph::stress_points_per_node(c), 2);
  EXPECT_EQ(spsph::stress_points_per_node(OutsideConfiguration::IIIA), 3);
}

TEST(StressPointLayout, ParseRoundTripsAndRejectsUnknownNames) {
  for (auto c : all_inside) EXPECT_EQ(spsph::parse_inside_configuration(spsph::to_string(c)), c);
  for (auto c : all_outside) EXPECT_EQ(spsph::parse_outside_configuration(spsph::to_string(c)), c);
  EXPECT_EQ(spsph::parse_inside_configuration("SP2Reflected"), InsideConfiguration::SP2Reflected);
  EXPECT_EQ(spsph::parse_outside_configuration("IID"), OutsideConfiguration::IID);
  try {
    spsph::parse_inside_configuration("SP5");
    FAIL() << "SP5 accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'SP5'"), std::string::npos) << what;
    EXPECT_NE(what.find("SP1, SP2, SP3, SP2Reflected, SP4"), std::string::npos) << what;
  }
  EXPECT_EQ(spsph::parse_outside_configuration("IIIA"), OutsideConfiguration::IIIA);
  try {
    spsph::parse_outside_configuration("IIIB");
    FAIL() << "IIIB accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'IIIB'"), std::string::npos) << what;
    EXPECT_NE(what.find("IA, IB, IIA, IIB, IIC, IID, IIIA"), std::string::npos) << what;
  }
  EXPECT_THROW(spsph::parse_inside_configuration("sp1"), std::invalid_argument);
  EXPECT_THROW(spsph::parse_outside_configuration(""), std::invalid_argument);
}

TEST(StressPointLayout, InsideCountsOn21x21Nodes) {
  const auto b = block2(21, 21, 0.01);  // 400 quads
  const std::map<InsideConfiguration, std::size_t> expected = {{InsideConfiguration::SP1, 400},
                                                               {InsideConfiguration::SP2, 800},
                                                               {InsideConfiguration::SP3, 1200},
                                                               {InsideConfiguration::SP2Reflected, 800},
                                                               {InsideConfiguration::SP4, 1600}};
  for (const auto& [config, n] : expected)
    EXPECT_EQ((spsph::make_inside_stress_points<2, Space>(b, config).size()), n) << spsph::to_string(config);
  // A non-square block: 7 x 4 quads.
  EXPECT_EQ((spsph::make_inside_stress_points<2, Space>(block2(8, 5, 0.1), InsideConfiguration::SP3).size()),
            std::size_t(7 * 4 * 3));
}

TEST(StressPointLayout, OutsideCountsAndOwnership) {
  const auto b = block2(21, 21, 0.01);  // 441 nodes
  const auto nodes = spsph::make_lattice_nodes<2, Space>(b);
  for (auto c : all_outside) {
    const auto sp = spsph::make_outside_stress_points<2, Space>(nodes, b.spacing, c);
    const std::size_t n_sp = static_cast<std::size_t>(spsph::stress_points_per_node(c));
    ASSERT_EQ(sp.size(), 441 * n_sp) << spsph::to_string(c);
    const auto owner = spsph::test::to_host(sp.owner);
    std::vector<std::size_t> owned(nodes.size(), 0);
    for (std::size_t p = 0; p < sp.size(); ++p) {
      ASSERT_GE(owner(p), 0);
      ASSERT_LT(owner(p), static_cast<int>(nodes.size()));
      EXPECT_EQ(static_cast<std::size_t>(owner(p)), p / n_sp);  // numbered node by node
      ++owned[static_cast<std::size_t>(owner(p))];
    }
    for (std::size_t i = 0; i < nodes.size(); ++i) EXPECT_EQ(owned[i], n_sp) << "node " << i;
  }
  EXPECT_EQ((spsph::make_outside_stress_points<2, Space>(nodes, b.spacing, OutsideConfiguration::IIB).size()),
            std::size_t(882));
}

// ---------------------------------------------------------------------------------------------
// Inside approach

TEST(StressPointLayout, InsidePointsLieStrictlyInsideTheBlockAndOffTheNodes) {
  const auto b = block2(9, 6, 0.05, -0.3, 1.2);
  const Real tol = 1e-9 * b.spacing;
  for (auto c : all_inside) {
    const auto sp = spsph::make_inside_stress_points<2, Space>(b, c);
    for (const auto& p : positions2(sp)) {
      for (int d = 0; d < 2; ++d) {
        EXPECT_GT(p[d], b.origin[d] + tol) << spsph::to_string(c);
        EXPECT_LT(p[d], b.origin[d] + (b.count[d] - 1) * b.spacing - tol) << spsph::to_string(c);
      }
      // Not on a lattice line: every offset is a multiple of dx/6 that is not a multiple of dx.
      const Real fx = (p[0] - b.origin[0]) / b.spacing, fy = (p[1] - b.origin[1]) / b.spacing;
      EXPECT_GT(std::abs(fx - std::round(fx)), 0.1) << spsph::to_string(c);
      EXPECT_GT(std::abs(fy - std::round(fy)), 0.1) << spsph::to_string(c);
    }
  }
}

TEST(StressPointLayout, InsideExactPositionsInOneQuad) {
  const Real dx = 0.2, x0 = 0.5, y0 = -1.0;
  const auto b = block2(2, 2, dx, x0, y0);  // a single quad, node 1 at (x0, y0)
  const Real t = 1.0 / 3.0;
  const std::map<InsideConfiguration, std::vector<Point>> expected = {
      {InsideConfiguration::SP1, {{0.5, 0.5}}},
      {InsideConfiguration::SP2, {{t, t}, {2 * t, 2 * t}}},
      {InsideConfiguration::SP3, {{t, t}, {2 * t, t}, {0.5, 5.0 / 6.0}}},
      {InsideConfiguration::SP2Reflected, {{2 * t, t}, {t, 2 * t}}},
      {InsideConfiguration::SP4, {{t, t}, {2 * t, 2 * t}, {2 * t, t}, {t, 2 * t}}},
  };
  for (const auto& [config, offsets] : expected) {
    const auto got = positions2(spsph::make_inside_stress_points<2, Space>(b, config));
    ASSERT_EQ(got.size(), offsets.size()) << spsph::to_string(config);
    for (std::size_t k = 0; k < offsets.size(); ++k) {  // in this order
      EXPECT_NEAR(got[k][0], x0 + offsets[k][0] * dx, 1e-15) << spsph::to_string(config) << " #" << k;
      EXPECT_NEAR(got[k][1], y0 + offsets[k][1] * dx, 1e-15) << spsph::to_string(config) << " #" << k;
    }
  }
}

TEST(StressPointLayout, InsideSP2AndSP3AreTriangleCentroidsOfTheNodes) {
  // Nodes 1-4 clockwise from bottom-left (Section 4.8.4), read from the generated lattice itself.
  const auto b = block2(2, 2, 0.3, 2.0, 1.0);
  const auto x = spsph::test::to_host(spsph::make_lattice_nodes<2, Host>(b).position);
  auto node = [&](int i) { return Point{x(i, 0), x(i, 1)}; };
  const Point n1 = node(0), n4 = node(1), n2 = node(2), n3 = node(3);  // x index fastest
  const Point centre = {(n1[0] + n2[0] + n3[0] + n4[0]) / 4, (n1[1] + n2[1] + n3[1] + n4[1]) / 4};
  auto centroid = [](Point a, Point c, Point d) { return Point{(a[0] + c[0] + d[0]) / 3, (a[1] + c[1] + d[1]) / 3}; };

  expect_same_sets(positions2(spsph::make_inside_stress_points<2, Space>(b, InsideConfiguration::SP1)), {centre},
                   1e-14);
  // SP2: the two triangles made by joining nodes 2 and 4.
  expect_same_sets(positions2(spsph::make_inside_stress_points<2, Space>(b, InsideConfiguration::SP2)),
                   {centroid(n1, n2, n4), centroid(n2, n3, n4)}, 1e-14);
  // SP3: triangles (1,2,4), (1,3,4) and (2,3,centre).
  expect_same_sets(positions2(spsph::make_inside_stress_points<2, Space>(b, InsideConfiguration::SP3)),
                   {centroid(n1, n2, n4), centroid(n1, n3, n4), centroid(n2, n3, centre)}, 1e-14);
  // Reflected SP2: the triangles made by joining nodes 1 and 3.
  expect_same_sets(positions2(spsph::make_inside_stress_points<2, Space>(b, InsideConfiguration::SP2Reflected)),
                   {centroid(n1, n3, n4), centroid(n1, n2, n3)}, 1e-14);
}

TEST(StressPointLayout, InsideSP4IsSP2UnionReflectedSP2) {
  const auto b = block2(7, 5, 0.04, 0.1, 0.2);
  auto sp4 = positions2(spsph::make_inside_stress_points<2, Space>(b, InsideConfiguration::SP4));
  auto both = positions2(spsph::make_inside_stress_points<2, Space>(b, InsideConfiguration::SP2));
  const auto refl = positions2(spsph::make_inside_stress_points<2, Space>(b, InsideConfiguration::SP2Reflected));
  both.insert(both.end(), refl.begin(), refl.end());
  EXPECT_EQ(sp4.size(), std::size_t(6 * 4 * 4));
  expect_same_sets(sp4, both, 1e-12);
  // Reflected SP2 is SP2 mirrored about the block's vertical mid-line (Section 5.4).
  const Real mid = b.origin[0] + 0.5 * (b.count[0] - 1) * b.spacing;
  auto mirrored = positions2(spsph::make_inside_stress_points<2, Space>(b, InsideConfiguration::SP2));
  for (auto& p : mirrored) p[0] = 2 * mid - p[0];
  expect_same_sets(mirrored, refl, 1e-12);
}

TEST(StressPointLayout, InsideQuadNumberingIsXFastest) {
  const auto b = block2(5, 4, 0.1, 1.0, 2.0);  // 4 x 3 quads
  const auto p = positions2(spsph::make_inside_stress_points<2, Space>(b, InsideConfiguration::SP2));
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i) {
      const std::size_t q = static_cast<std::size_t>(i + 4 * j);
      EXPECT_NEAR(p[2 * q][0], 1.0 + (i + 1.0 / 3.0) * 0.1, 1e-14);
      EXPECT_NEAR(p[2 * q][1], 2.0 + (j + 1.0 / 3.0) * 0.1, 1e-14);
      EXPECT_NEAR(p[2 * q + 1][0], 1.0 + (i + 2.0 / 3.0) * 0.1, 1e-14);
      EXPECT_NEAR(p[2 * q + 1][1], 2.0 + (j + 2.0 / 3.0) * 0.1, 1e-14);
    }
}

TEST(StressPointLayout, InsideMassIsInteriorNodeMassOverPointsPerQuad) {
  const auto b = block2(11, 6, 0.02);
  const Real interior_node_mass = b.density * b.spacing * b.spacing;  // Eqs. (4.21)-(4.22)
  for (auto c : all_inside) {
    const auto sp = spsph::make_inside_stress_points<2, Space>(b, c);
    const auto m = spsph::test::to_host(sp.mass);
    const auto rho = spsph::test::to_host(sp.density);
    const auto owner = spsph::test::to_host(sp.owner);
    const auto sigma = spsph::test::to_host(sp.stress);
    const auto u = spsph::test::to_host(sp.velocity);
    const auto eps = spsph::test::to_host(sp.plastic_strain);
    for (std::size_t p = 0; p < sp.size(); ++p) {
      EXPECT_DOUBLE_EQ(m(p), interior_node_mass / spsph::stress_points_per_quad(c)) << spsph::to_string(c);
      EXPECT_EQ(rho(p), b.density);
      EXPECT_EQ(owner(p), -1);
      for (int k = 0; k < sp.stress_components; ++k) EXPECT_EQ(sigma(p, k), 0.0);
      EXPECT_EQ(u(p, 0), 0.0);
      EXPECT_EQ(u(p, 1), 0.0);
      EXPECT_EQ(eps(p), 0.0);
    }
  }
}

TEST(StressPointLayout, InsideTotalMassAgainstTheNodes) {
  // Section 4.8.4: inside-approach stress-points ignore the boundary node masses, so Eq. (4.139)
  // holds only by coincidence. With the Section 4.2.1 edge/corner fractions a node-centred
  // rectangle's nodes total rho (nx-1)(ny-1) dx^2, the same as the stress-points; with full volumes
  // on every node the nodes carry rho dx^2 (nx + ny - 1) more.
  const int nx = 21, ny = 13;
  auto b = block2(nx, ny, 0.01);
  const Real cell = b.density * b.spacing * b.spacing;
  for (auto c : all_inside) {
    const Real sp_total = host_sum(spsph::make_inside_stress_points<2, Space>(b, c).mass);
    EXPECT_NEAR(sp_total, cell * (nx - 1) * (ny - 1), 1e-12 * sp_total) << spsph::to_string(c);
  }
  const Real fractions_total = host_sum(spsph::make_lattice_nodes<2, Space>(b).mass);
  const Real sp_total = host_sum(spsph::make_inside_stress_points<2, Space>(b, InsideConfiguration::SP3).mass);
  EXPECT_NEAR(fractions_total - sp_total, 0.0, 1e-12 * sp_total);

  b.face_volume_fractions = false;
  const Real full_total = host_sum(spsph::make_lattice_nodes<2, Space>(b).mass);
  const Real sp_total_full = host_sum(spsph::make_inside_stress_points<2, Space>(b, InsideConfiguration::SP3).mass);
  EXPECT_DOUBLE_EQ(sp_total_full, sp_total);  // the rule does not look at the node masses
  EXPECT_NEAR(full_total - sp_total_full, cell * (nx + ny - 1), 1e-12 * full_total);
  EXPECT_GT(full_total - sp_total_full, 0.0);
}

TEST(StressPointLayout, InsideRejectsBadBlocksAnd3D) {
  EXPECT_THROW((spsph::make_inside_stress_points<2, Space>(block2(1, 5, 0.1), InsideConfiguration::SP1)),
               std::invalid_argument);  // no quads along x
  EXPECT_THROW((spsph::make_inside_stress_points<2, Space>(block2(4, 4, 0.0), InsideConfiguration::SP1)),
               std::invalid_argument);  // dx = 0
  spsph::LatticeBlock<3> b3;
  for (int d = 0; d < 3; ++d) b3.count[d] = 3;
  b3.spacing = 0.1;
  b3.density = 2000;
  try {
    spsph::make_inside_stress_points<3, Space>(b3, InsideConfiguration::SP2);
    FAIL() << "3D accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not defined in 3D"), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------------------------------------
// Outside approach

TEST(StressPointLayout, OutsideOffsetsPerConfiguration) {
  const auto b = block2(4, 3, 0.06, -1.0, 0.5);
  const auto nodes = spsph::make_lattice_nodes<2, Space>(b);
  const auto xn = spsph::test::to_host(nodes.position);
  const Real l = 0.25, r = l * b.spacing;
  // Signs (sx, sy) of (sx r, sy r), Eq. (4.138); IA/IB: the side choice documented in the header.
  const std::map<OutsideConfiguration, std::vector<Point>> signs = {
      {OutsideConfiguration::IA, {{1, 1}}},
      {OutsideConfiguration::IB, {{-1, 1}}},
      {OutsideConfiguration::IIA, {{-1, -1}, {1, -1}}},           // two below
      {OutsideConfiguration::IIB, {{1, 1}, {-1, -1}}},            // upper-right / lower-left
      {OutsideConfiguration::IIC, {{-1, 1}, {1, 1}}},             // two above
      {OutsideConfiguration::IID, {{-1, 1}, {1, -1}}},            // upper-left / lower-right
      {OutsideConfiguration::IIIA, {{-1, -1}, {1, -1}, {1, 1}}},  // IIA + IA (our reading)
  };
  spsph::StressPointLayoutOptions options;
  options.offset_fraction = l;
  for (const auto& [config, s] : signs) {
    const auto sp = spsph::make_outside_stress_points<2, Space>(nodes, b.spacing, config, options);
    const auto x = positions2(sp);
    ASSERT_EQ(x.size(), nodes.size() * s.size());
    for (std::size_t i = 0; i < nodes.size(); ++i)
      for (std::size_t k = 0; k < s.size(); ++k) {
        const std::size_t p = i * s.size() + k;
        EXPECT_NEAR(x[p][0] - xn(i, 0), s[k][0] * r, 1e-14) << spsph::to_string(config) << " node " << i;
        EXPECT_NEAR(x[p][1] - xn(i, 1), s[k][1] * r, 1e-14) << spsph::to_string(config) << " node " << i;
      }
  }
  // IA and IB differ only in the side of the node (Section 6.2).
  const auto ia = positions2(spsph::make_outside_stress_points<2, Space>(nodes, b.spacing, OutsideConfiguration::IA));
  const auto ib = positions2(spsph::make_outside_stress_points<2, Space>(nodes, b.spacing, OutsideConfiguration::IB));
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    EXPECT_NEAR(ia[i][0] - xn(i, 0), -(ib[i][0] - xn(i, 0)), 1e-14);
    EXPECT_NEAR(ia[i][1], ib[i][1], 1e-14);
  }
}

TEST(StressPointLayout, OutsideMassIsConservedExactly) {
  const auto b = block2(21, 21, 0.01);
  const auto nodes = spsph::make_lattice_nodes<2, Space>(b);
  const auto mn = spsph::test::to_host(nodes.mass);
  const Real node_total = host_sum(nodes.mass);
  for (auto c : all_outside) {
    const auto sp = spsph::make_outside_stress_points<2, Space>(nodes, b.spacing, c);
    const auto m = spsph::test::to_host(sp.mass);
    const auto owner = spsph::test::to_host(sp.owner);
    const std::size_t n_sp = static_cast<std::size_t>(spsph::stress_points_per_node(c));
    std::vector<Real> per_node(nodes.size(), 0.0);
    Real total = 0;
    for (std::size_t p = 0; p < sp.size(); ++p) {
      EXPECT_EQ(m(p), mn(static_cast<std::size_t>(owner(p))) / static_cast<Real>(n_sp));
      per_node[static_cast<std::size_t>(owner(p))] += m(p);
      total += m(p);
    }
    Real grouped_total = 0;        // summed node by node, in the order of host_sum(nodes.mass)
    const bool exact = n_sp != 3;  // m / 2 + m / 2 == m: halving is exact; thirds are not
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      if (exact) {
        EXPECT_EQ(per_node[i], mn(i));
      }
      EXPECT_NEAR(per_node[i], mn(i), 4e-16 * mn(i));
      grouped_total += per_node[i];
    }
    if (exact) {
      EXPECT_EQ(grouped_total, node_total) << spsph::to_string(c);
    }
    // In stress-point order the sum differs only by round-off (882 terms).
    EXPECT_NEAR(total, node_total, 1e-13 * node_total) << spsph::to_string(c);
  }
}

TEST(StressPointLayout, OutsideTakesDensityAndVelocityFromOwnerAcrossSpaces) {
  // Nodes in the default space with varied fields; stress-points built in HostSpace.
  const auto b = block2(5, 4, 0.1);
  auto host_nodes = spsph::make_lattice_nodes<2, Host>(b);
  for (std::size_t i = 0; i < host_nodes.size(); ++i) {
    host_nodes.density(i) = 1800 + 10.0 * static_cast<Real>(i);
    host_nodes.velocity(i, 0) = 0.1 * static_cast<Real>(i);
    host_nodes.velocity(i, 1) = -0.2 * static_cast<Real>(i);
  }
  const auto nodes = spsph::copy_nodes_to<Space>(host_nodes);
  const auto sp = spsph::make_outside_stress_points<2, Host>(nodes, b.spacing, OutsideConfiguration::IID);
  for (std::size_t p = 0; p < sp.size(); ++p) {
    const std::size_t i = static_cast<std::size_t>(sp.owner(p));
    EXPECT_EQ(sp.density(p), host_nodes.density(i));
    EXPECT_EQ(sp.velocity(p, 0), host_nodes.velocity(i, 0));
    EXPECT_EQ(sp.velocity(p, 1), host_nodes.velocity(i, 1));
    EXPECT_EQ(sp.plastic_strain(p), 0.0);
  }
}

TEST(StressPointLayout, IIBInteriorEqualsSP2ForRDxOverThree) {
  // Section 4.8.4: with r = dx/3 the interior node-stress-point arrangement of IIB is that of SP2.
  // The interior stress-points of IIB are those inside the block; the others stick out of its
  // faces.
  const auto b = block2(21, 21, 0.01, 0.3, -0.7);
  const auto nodes = spsph::make_lattice_nodes<2, Space>(b);
  auto interior = [&](const std::vector<Point>& all) {
    std::vector<Point> in;
    for (const auto& p : all) {
      bool inside = true;
      for (int d = 0; d < 2; ++d)
        inside = inside && p[d] > b.origin[d] && p[d] < b.origin[d] + (b.count[d] - 1) * b.spacing;
      if (inside) in.push_back(p);
    }
    return in;
  };
  const auto iib = positions2(spsph::make_outside_stress_points<2, Space>(nodes, b.spacing, OutsideConfiguration::IIB));
  const auto sp2 = positions2(spsph::make_inside_stress_points<2, Space>(b, InsideConfiguration::SP2));
  const auto iib_in = interior(iib);
  EXPECT_EQ(iib.size(), std::size_t(882));
  EXPECT_EQ(iib_in.size(), std::size_t(800));  // 2 x 41 points stick out
  EXPECT_EQ(interior(sp2).size(), sp2.size());
  expect_same_sets(iib_in, sp2, 1e-12);

  // Likewise (derived, not stated in the text): IID's interior is reflected SP2.
  const auto iid = positions2(spsph::make_outside_stress_points<2, Space>(nodes, b.spacing, OutsideConfiguration::IID));
  expect_same_sets(interior(iid),
                   positions2(spsph::make_inside_stress_points<2, Space>(b, InsideConfiguration::SP2Reflected)), 1e-12);
}

TEST(StressPointLayout, OutsideOffsetFractionMustBeInZeroHalf) {
  const auto b = block2(3, 3, 0.1);
  const auto nodes = spsph::make_lattice_nodes<2, Space>(b);
  for (Real l : {0.0, -0.1, 0.5000001, 1.0, std::numeric_limits<Real>::quiet_NaN()}) {
    spsph::StressPointLayoutOptions options;
    options.offset_fraction = l;
    EXPECT_THROW((spsph::make_outside_stress_points<2, Space>(nodes, b.spacing, OutsideConfiguration::IIB, options)),
                 std::invalid_argument)
        << "l = " << l;
  }
  EXPECT_THROW((spsph::make_outside_stress_points<2, Space>(nodes, 0.0, OutsideConfiguration::IIB)),
               std::invalid_argument);
  // l = 1/2 is allowed: IIB points of diagonal neighbours then meet at the quad centres.
  spsph::StressPointLayoutOptions half;
  half.offset_fraction = 0.5;
  const auto x =
      positions2(spsph::make_outside_stress_points<2, Space>(nodes, b.spacing, OutsideConfiguration::IIB, half));
  EXPECT_NEAR(x[0][0], 0.05, 1e-15);  // node 0 at the origin, (+r, +r)
  EXPECT_NEAR(x[0][1], 0.05, 1e-15);
  EXPECT_NEAR(x[2 * 4 + 1][0], 0.05, 1e-15);  // node 4 at (dx, dx), (-r, -r)
  EXPECT_NEAR(x[2 * 4 + 1][1], 0.05, 1e-15);
}

TEST(StressPointLayout, OutsideRejects3D) {
  spsph::LatticeBlock<3> b3;
  for (int d = 0; d < 3; ++d) b3.count[d] = 2;
  b3.spacing = 0.1;
  b3.density = 2000;
  const auto nodes = spsph::make_lattice_nodes<3, Space>(b3);
  try {
    spsph::make_outside_stress_points<3, Space>(nodes, 0.1, OutsideConfiguration::IIB);
    FAIL() << "3D accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not defined in 3D"), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------------------------------------
// 1D: the bar of Dyka, Randles and Ingel (1995), two stress-points on either side of each node

TEST(StressPointLayout, OneDimensionalBar) {
  spsph::LatticeBlock<1> b;
  b.count[0] = 41;  // Case 5.2a: 41 nodes, 82 stress-points
  b.spacing = 0.0033325;
  b.density = 7850;
  const auto nodes = spsph::make_lattice_nodes<1, Space>(b);
  const auto xn = spsph::test::to_host(nodes.position);
  const Real r = b.spacing / 3;
  for (auto c :
       {OutsideConfiguration::IIA, OutsideConfiguration::IIB, OutsideConfiguration::IIC, OutsideConfiguration::IID}) {
    const auto sp = spsph::make_outside_stress_points<1, Space>(nodes, b.spacing, c);
    ASSERT_EQ(sp.size(), std::size_t(82));
    const auto x = spsph::test::to_host(sp.position);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      EXPECT_NEAR(x(2 * i, 0), xn(i, 0) - r, 1e-15);      // left of node i
      EXPECT_NEAR(x(2 * i + 1, 0), xn(i, 0) + r, 1e-15);  // right of node i
    }
    EXPECT_NEAR(host_sum(sp.mass), host_sum(nodes.mass), 1e-12 * host_sum(nodes.mass));
  }
  // IIIA would stack two of its three stress-points on one spot in 1D.
  EXPECT_THROW((spsph::make_outside_stress_points<1, Space>(nodes, b.spacing, OutsideConfiguration::IIIA)),
               std::invalid_argument);
  const auto ia = spsph::test::to_host(
      spsph::make_outside_stress_points<1, Space>(nodes, b.spacing, OutsideConfiguration::IA).position);
  const auto ib = spsph::test::to_host(
      spsph::make_outside_stress_points<1, Space>(nodes, b.spacing, OutsideConfiguration::IB).position);
  EXPECT_NEAR(ia(3, 0) - xn(3, 0), r, 1e-15);
  EXPECT_NEAR(ib(3, 0) - xn(3, 0), -r, 1e-15);

  // Inside approach in 1D: SP1 midway between neighbouring nodes, SP2 at the thirds.
  const auto sp1 = spsph::make_inside_stress_points<1, Space>(b, InsideConfiguration::SP1);
  ASSERT_EQ(sp1.size(), std::size_t(40));
  const auto x1 = spsph::test::to_host(sp1.position);
  for (std::size_t q = 0; q < 40; ++q) EXPECT_NEAR(x1(q, 0), (q + 0.5) * b.spacing, 1e-15);
  EXPECT_EQ((spsph::make_inside_stress_points<1, Space>(b, InsideConfiguration::SP2).size()), std::size_t(80));
  EXPECT_THROW((spsph::make_inside_stress_points<1, Space>(b, InsideConfiguration::SP3)), std::invalid_argument);
  EXPECT_THROW((spsph::make_inside_stress_points<1, Space>(b, InsideConfiguration::SP4)), std::invalid_argument);
}

}  // namespace
