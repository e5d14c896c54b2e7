// Patch test of Stress-Particle SPH (issue 4): on a uniform 2D lattice with a linear velocity
// field u = u0 + G x, every interpolation method (Average, SPH-CSPM/Shepard, MLS) and every
// stress-point configuration (inside SP1, SP2, SP3, reflected SP2, SP4; outside IA-IIIA) gives the
// exact velocity gradient G on the interior stress-points, with the CSPM-corrected gradient
// (Eqs. (4.79)-(4.81)) of Eq. (4.153).
//
// Why CSPM, and why it is exact whatever the interpolation: the difference form
// sum_i V_i (u_i - u_j) grad W_ji equals G A_j plus (u(x_j) - u_j) sum_i V_i grad W_ji. On a
// lattice the second sum vanishes at points of symmetry (nodes, quad centres) but not at, e.g., the
// SP2 points (1/3, 1/3); there the interpolation error u(x_j) - u_j of Shepard or Average leaks in.
// Measured below: without CSPM, and with Average/Shepard, that leak is small but far above
// round-off; with MLS (exact for linear fields) it vanishes. The test therefore asserts round-off
// for MLS in every configuration, and for Shepard/Average reports and bounds the leak.

#include "TestCommon.hpp"
#include "reference/DirectInterpolation.hpp"
#include "reference/UnfusedVelocityGradient.hpp"

#include <spsph/core/Lattice.hpp>
#include <spsph/core/SmoothingKernel.hpp>
#include <spsph/core/StressPointLayout.hpp>
#include <spsph/kernels/CspmCorrection.hpp>
#include <spsph/kernels/VelocityGradient.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using spsph::Real;
using Exec = spsph::DefaultExecSpace;
using MS = Exec::memory_space;

constexpr double dx = 0.1;
constexpr int side = 16;
constexpr double grad[2][2] = {{0.3, -1.1}, {0.7, 0.25}};  // G[a][b] = du_a / dx_b

spsph::LatticeBlock<2> block() {
  spsph::LatticeBlock<2> b;
  b.count = {side, side};
  b.spacing = dx;
  b.density = 1800;
  return b;
}

struct PatchResult {
  double worst_error = 0;  // max |grad - G| over interior stress-points, relative to |G|
  int interior = 0;
};

PatchResult patch(const spsph::StressPointSet<2, MS>& points, spsph::InterpolationMethod method, bool cspm,
                  double h_over_dx) {
  auto nodes = spsph::make_lattice_nodes<2, MS>(block());
  {
    auto x = spsph::test::to_host(nodes.position);
    auto u = Kokkos::create_mirror_view(nodes.velocity);
    for (std::size_t i = 0; i < nodes.size(); ++i)
      for (int a = 0; a < 2; ++a) u(i, a) = 0.4 + grad[a][0] * x(i, 0) + grad[a][1] * x(i, 1);
    Kokkos::deep_copy(nodes.velocity, u);
  }
  const spsph::CubicSplineKernel<2> w(h_over_dx * dx);
  const auto to_nodes = spsph::find_neighbours(Exec(), points.position, nodes.position, w.support_radius());
  spsph::interpolate(Exec(), method, to_nodes, points.position, nodes.position, nodes.mass, nodes.density, w,
                     nodes.velocity, points.velocity);
  spsph::TensorField<2, MS> correction, g("grad", points.size());
  if (cspm) {
    correction = spsph::TensorField<2, MS>("cspm", points.size());
    spsph::compute_cspm_correction(Exec(), to_nodes, points.position, nodes.position, nodes.mass, nodes.density, w,
                                   correction);
  }
  spsph::compute_velocity_gradient(Exec(), to_nodes, points.position, points.velocity, nodes.position, nodes.velocity,
                                   nodes.mass, nodes.density, w, g, correction);
  const auto gh = spsph::test::to_host(g);
  const auto xp = spsph::test::to_host(points.position);
  PatchResult r;
  const double margin = w.support_radius() + 0.5 * dx, hi = (side - 1) * dx - margin;
  for (std::size_t j = 0; j < points.size(); ++j) {
    if (xp(j, 0) < margin || xp(j, 0) > hi || xp(j, 1) < margin || xp(j, 1) > hi) continue;
    ++r.interior;
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) {
        EXPECT_TRUE(std::isfinite(gh(j, a, b))) << "stress-point " << j;  // std::max would drop a NaN
        r.worst_error = std::max(r.worst_error, std::abs(gh(j, a, b) - grad[a][b]) / 1.1);
      }
  }
  return r;
}

struct Layout {
  std::string name;
  spsph::StressPointSet<2, MS> points;
};

std::vector<Layout> all_layouts() {
  std::vector<Layout> out;
  using IC = spsph::InsideConfiguration;
  for (auto c : {IC::SP1, IC::SP2, IC::SP3, IC::SP2Reflected, IC::SP4})
    out.push_back({spsph::to_string(c), spsph::make_inside_stress_points<2, MS>(block(), c)});
  using OC = spsph::OutsideConfiguration;
  const auto nodes = spsph::make_lattice_nodes<2, MS>(block());
  for (auto c : {OC::IA, OC::IB, OC::IIA, OC::IIB, OC::IIC, OC::IID, OC::IIIA})
    out.push_back({spsph::to_string(c), spsph::make_outside_stress_points<2, MS>(nodes, dx, c)});
  return out;
}

TEST(StressParticlePatch, MlsGivesTheExactVelocityGradientInEveryConfiguration) {
  for (const auto& layout : all_layouts())
    for (double h : {1.0, 1.2}) {
      const auto r = patch(layout.points, spsph::InterpolationMethod::Mls, true, h);
      EXPECT_GT(r.interior, 20) << layout.name;
      EXPECT_LT(r.worst_error, 1e-12) << layout.name << " h/dx " << h;
    }
}

TEST(StressParticlePatch, ShepardAndAverageAreExactAtSymmetricPointsAndCloseElsewhere) {
  for (const auto method : {spsph::InterpolationMethod::Shepard, spsph::InterpolationMethod::Average})
    for (const auto& layout : all_layouts()) {
      const auto r = patch(layout.points, method, true, 1.0);
      std::printf("%-8s %-14s worst relative gradient error %.2e\n", spsph::to_string(method), layout.name.c_str(),
                  r.worst_error);
      // SP1 sits at the quad centres, a point of symmetry of the lattice: exact.
      if (layout.name == "SP1") {
        EXPECT_LT(r.worst_error, 1e-12) << spsph::to_string(method);
      }
      // Measured leak (h = dx): Shepard <= 4.7e-5 (SP3), Average <= 2.1e-3 (SP3) of |G|.
      const double bound = method == spsph::InterpolationMethod::Shepard ? 1e-4 : 5e-3;
      EXPECT_LT(r.worst_error, bound) << spsph::to_string(method) << " " << layout.name;
    }
}

TEST(StressParticlePatch, WithoutCspmTheLatticeSumsLeaveAnErrorOffTheSymmetryPoints) {
  // The test can fail: the uncorrected gradient of Eq. (4.153) is not exact at SP2's points.
  const auto layouts = all_layouts();
  const auto r = patch(layouts[1].points, spsph::InterpolationMethod::Mls, false, 1.0);
  EXPECT_GT(r.worst_error, 1e-6);
  EXPECT_LT(r.worst_error, 3e-2);  // measured 1.11e-2 of |G|
}

}  // namespace
