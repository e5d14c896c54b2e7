// The coarse soil-collapse cases of issue 5 (thesis Sections 5.5, 6.2-6.4, after Bui et al. 2008):
// a 4 m x 2 m Drucker-Prager block collapsing against a no-slip wall onto a no-slip floor,
// dx = 0.08 m. Each test runs a bundled case to 2.5 s and checks the flow metrics the driver
// writes (core/FlowMetrics.hpp): clumping (the tensile instability's node pairing), interior gaps
// (cracks), stop time, run-out, and the final free surface.

#include "BundledCaseRun.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace {

using spsph::test::metric;
using spsph::test::run_bundled;

const std::vector<double>& series(const spsph::io::RunSummary& s, const std::string& name) {
  for (const auto& [k, v] : s.series)
    if (k == name) return v;
  static const std::vector<double> none;
  ADD_FAILURE() << "no series " << name;
  return none;
}

/// RMS difference [m] of two final free surfaces over the x bins both cover.
double surface_difference(const spsph::io::RunSummary& a, const spsph::io::RunSummary& b, double dx) {
  std::map<long, double> ha;
  const auto &xa = series(a, "free_surface_x"), &ya = series(a, "free_surface_height");
  for (std::size_t k = 0; k < xa.size(); ++k) ha[std::lround(xa[k] / dx)] = ya[k];
  const auto &xb = series(b, "free_surface_x"), &yb = series(b, "free_surface_height");
  double sum = 0;
  int n = 0;
  for (std::size_t k = 0; k < xb.size(); ++k) {
    const auto it = ha.find(std::lround(xb[k] / dx));
    if (it == ha.end()) continue;
    sum += std::pow(it->second - yb[k], 2);
    ++n;
  }
  EXPECT_GT(n, 20) << "the free surfaces hardly overlap";
  return n > 0 ? std::sqrt(sum / n) : INFINITY;
}

constexpr double dx = 0.08;
// Two kinds of reference, kept apart:
// - From the thesis (validation): fractures without treatment and none with artificial stress or
//   Stress-Particle SPH (Figs. 5.18-5.23), the stop time of about 1.4 s (Sections 5.5.1, 6.4.2).
// - REGRESSION checks, not validation: the thesis quotes no run-out for these cases, so the run-out
//   bands below are our own full-resolution runs (dx = 0.04 m, cases/collapse_*.toml, 2.5 s,
//   measured 2026-12-12, issue 5's closing note), widened by a few coarse dx. They catch a change of
//   behaviour, not an error against an outside reference (the coarse Standard SPH run-out sits
//   0.25 m from the fine one: 0.56 against 0.81 m). tools/validate_all.py reports the thesis's
//   quantities beside ours in docs/validation.md.
constexpr int CLUMPED_STD_MIN = 4;                          // coarse: 10 nodes paired closer than dx/2 (fine: 28)
constexpr double REGRESSION_RUNOUT_COHESIVE = 0.81;         // fine Standard SPH
constexpr double REGRESSION_RUNOUT_COHESIVE_TOL = 0.32;     // 4 coarse dx
constexpr double REGRESSION_RUNOUT_COHESIVE_SP = 0.50;      // fine outside IIB velocity-vector
constexpr double REGRESSION_RUNOUT_COHESIVE_SP_TOL = 0.08;  // 1 coarse dx
constexpr double STOP_TOL = 0.2;                            // s; fine: 1.45 s, coarse 1.35 s
// Non-cohesive: the fine outside IIB run goes 3.53 m (coarse 3.60 m). Standard SPH sheds a tail one
// node thick along the floor whose reach grows with resolution (fine 4.65 m, coarse 3.71 m), so
// its run-out and the velocity-vector one's are only held within a looser band of the fine IIB's.
constexpr double REGRESSION_RUNOUT_NONCOHESIVE = 3.53;
constexpr double REGRESSION_RUNOUT_NONCOHESIVE_TOL = 0.24;       // 3 coarse dx, outside IIB
constexpr double REGRESSION_RUNOUT_NONCOHESIVE_TAIL_TOL = 0.64;  // 8 coarse dx, Standard SPH and velocity-vector
constexpr double SURFACE_TOL = 0.1;  // m, RMS over the common x bins (measured 0.05 for IIB)

// ---- cohesive soil (c = 5 kPa) ------------------------------------------------------------------

TEST(CohesiveCollapse, StandardSphWithoutTreatmentClumpsAndArtificialStressDoesNot) {
  const auto plain = run_bundled("collapse_cohesive_coarse", {}, "cohesive_std").result.summary;
  const auto treated =
      run_bundled("collapse_cohesive_coarse", {"method.artificial_stress.epsilon=0.5"}, "cohesive_std_as")
          .result.summary;
  EXPECT_GE(metric(plain, "clumped_nodes_max"), CLUMPED_STD_MIN) << "no tensile-instability pairing without treatment";
  EXPECT_EQ(metric(treated, "clumped_nodes_max"), 0) << "artificial stress should keep nodes apart";
  // Both fail along a band from the toe (thesis Fig. 5.18).
  for (const auto* s : {&plain, &treated}) {
    EXPECT_NEAR(metric(*s, "runout"), REGRESSION_RUNOUT_COHESIVE, REGRESSION_RUNOUT_COHESIVE_TOL);
  }
}

TEST(CohesiveCollapse, StressParticleVelocityVectorDoesNotFractureAndStops) {
  const auto s = run_bundled("collapse_cohesive_coarse_sp", {}, "cohesive_sp").result.summary;
  EXPECT_EQ(metric(s, "clumped_nodes_max"), 0);
  EXPECT_EQ(metric(s, "fracture_gaps_max"), 0);
  // Thesis (Sections 5.5.1, 6.4.2): the material stops at about 1.4 s.
  EXPECT_NEAR(metric(s, "stop_time"), 1.4, STOP_TOL);
  EXPECT_NEAR(metric(s, "runout"), REGRESSION_RUNOUT_COHESIVE_SP, REGRESSION_RUNOUT_COHESIVE_SP_TOL);
  // The front advances about 0.5 m and the skin allows a move of 0.1 x 2h / 2 = 9.6 mm between
  // builds (dx = 0.08 m, h = 1.2 dx): summary.json must count many builds, not only the set-up's.
  EXPECT_GT(metric(s, "neighbour_list_builds"), 50);
}

// ---- non-cohesive soil (c = 0) ------------------------------------------------------------------

TEST(NonCohesiveCollapse, StandardAndOutsideApproachFreeSurfacesMatch) {
  const auto standard = run_bundled("collapse_noncohesive_coarse", {}, "noncohesive_std").result.summary;
  const auto follow = run_bundled("collapse_noncohesive_coarse_sp", {}, "noncohesive_iib").result.summary;
  const auto vector =
      run_bundled("collapse_noncohesive_coarse_sp", {"stress_points.motion=velocity_vector"}, "noncohesive_vv")
          .result.summary;
  EXPECT_LT(surface_difference(standard, follow, dx), SURFACE_TOL);
  EXPECT_LT(surface_difference(standard, vector, dx), SURFACE_TOL);
  EXPECT_NEAR(metric(follow, "runout"), REGRESSION_RUNOUT_NONCOHESIVE, REGRESSION_RUNOUT_NONCOHESIVE_TOL);
  for (const auto* s : {&standard, &vector})
    EXPECT_NEAR(metric(*s, "runout"), REGRESSION_RUNOUT_NONCOHESIVE, REGRESSION_RUNOUT_NONCOHESIVE_TAIL_TOL);
  // All three come to rest (kinetic energy below 1e-3 of its peak) at about 2 s (fine IIB: 2.16 s).
  for (const auto* s : {&standard, &follow, &vector}) EXPECT_NEAR(metric(*s, "stop_time"), 2.0, 0.3);
}

// Thesis Section 6.2 (Fig. 6.4h): with two or three stress-points per node the outside approach
// "exhibit[s] the same behaviour as for Standard SPH". IIIA's geometry is our reading (three of the
// (+-r, +-r) corners, StressPointLayout.hpp). Measured (coarse): free surface 0.050 m RMS from
// Standard SPH's (IIB: 0.05), run-out 3.50 m, at rest at 2.09 s.
TEST(NonCohesiveCollapse, ThreeStressPointsPerNodeFollowStandardSph) {
  const auto standard = run_bundled("collapse_noncohesive_coarse", {}, "noncohesive_std3").result.summary;
  const auto iiia =
      run_bundled("collapse_noncohesive_coarse_sp", {"stress_points.configuration=\"IIIA\""}, "noncohesive_iiia")
          .result.summary;
  EXPECT_EQ(iiia.n_stress_points, 3u * 50 * 25);
  EXPECT_LT(surface_difference(standard, iiia, dx), SURFACE_TOL);
  EXPECT_NEAR(metric(iiia, "runout"), REGRESSION_RUNOUT_NONCOHESIVE, REGRESSION_RUNOUT_NONCOHESIVE_TOL);
  EXPECT_NEAR(metric(iiia, "stop_time"), 2.0, 0.3);
}

TEST(NonCohesiveCollapse, InsideApproachDegradesAtTheFront) {
  const auto standard = run_bundled("collapse_noncohesive_coarse", {}, "noncohesive_std2").result.summary;
  const auto inside = run_bundled("collapse_noncohesive_coarse_inside", {}, "noncohesive_inside").result.summary;
  // Thesis Fig. 5.29: the stress-points thin out at the front, whose nodes become unstable. Here
  // (measured): the front runs ~1 m beyond Standard SPH's, the free surface departs from it by
  // 0.16 m RMS (the outside approach: 0.05 m), and 58 nodes pair up (Standard SPH: 2).
  EXPECT_GT(surface_difference(standard, inside, dx), SURFACE_TOL);
  EXPECT_GT(metric(inside, "runout") - metric(standard, "runout"), 0.5);
  EXPECT_GE(metric(inside, "clumped_nodes_max"), 20);
  EXPECT_LE(metric(standard, "clumped_nodes_max"), 5);
}

}  // namespace
