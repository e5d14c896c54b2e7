// The vertical slope of Section 5.3 (Blanc 2011 set-up, 21 x 21 nodes, dx = 0.5 m) with
// Stress-Particle SPH, inside approach SP1 / SP2 / SP3 (400 / 800 / 1200 stress-points), next to
// Standard SPH; bundled cases cases/slope_{elastic,viscoplastic}_sp.toml.
//
// Roughness (summary metric syy_roughness, kernels/StressRoughness.hpp): RMS deviation of sigma_yy
// on the stress carriers (Standard SPH: nodes; Stress-Particle SPH: stress-points) from its
// linear-MLS smoothing with h = 1.5 dx. A smooth field scores ~0; zero-energy checkerboards score
// their amplitude. Quoted relative to rho g H = 196.2 kPa.

#include "BundledCaseRun.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

namespace {

using spsph::test::Completion;
using spsph::test::metric;
using spsph::test::run_bundled;

constexpr double rho_g = 2000 * 9.81, rho_g_h = rho_g * 10.0;

std::string configuration(const std::string& name) { return "stress_points.configuration=\"" + name + "\""; }

// Thesis settings (h = 0.8 dx, CSPM, damping 50 1/s, gravity ramped over 1 s, t = 2 s): every
// configuration settles to the lithostatic sigma_yy along the symmetry face, with a smooth field.
// Measured roughness: SP1 1.09 kPa, SP2 1.71 kPa, SP3 1.63 kPa; Standard SPH 1.47 kPa: at these
// settings our Standard SPH shows no zero-energy singularities (the thesis's does, Section 5.3.1,
// Figure 5.4).
TEST(StressParticleSlopes, ElasticSp1Sp2Sp3SettleToTheLithostaticStress) {
  const std::map<std::string, double> depth_of = {{"syy_x0_y2p5", 7.5}, {"syy_x0_y5", 5.0}, {"syy_x0_y7p5", 2.5}};
  for (const std::string sp : {"SP1", "SP2", "SP3"}) {
    const auto run = run_bundled("slope_elastic_sp", {configuration(sp)}, "slope_elastic_" + sp);
    for (const auto& [probe, depth] : depth_of) {
      const double syy = run.probes[probe].back();
      EXPECT_NEAR(syy, -rho_g * depth, 0.05 * rho_g * depth) << sp << " " << probe;  // measured within 2.7 %
    }
    // Base corner of the symmetry face: within 5 % (measured -187.3 to -187.8 kPa vs -196.2).
    EXPECT_NEAR(run.probes["syy_x0_y0"].back(), -rho_g_h, 0.06 * rho_g_h) << sp;
    EXPECT_LT(metric(run.result.summary, "kinetic_energy"), 1e-6) << sp;
    const double roughness = metric(run.result.summary, "syy_roughness");
    std::printf("elastic slope h = 0.8 dx, %s: syy roughness %.0f Pa (%.2f %% of rho g H)\n", sp.c_str(), roughness,
                100 * roughness / rho_g_h);
    EXPECT_LT(roughness, 0.015 * rho_g_h) << sp;
  }
}

// h = dx: Standard SPH's nodal scheme is unstable here (the stress grows without bound from about
// t = 0.3 s; measured roughness 2.3 kPa at 0.2 s, 464 kPa at 0.4 s, 66 MPa at 0.6 s, NaN by 1 s),
// while the stress-points keep sigma_yy smooth to t = 2 s (measured SP2 1.77 kPa). The Standard
// SPH run is stopped by the divergence check (measured: at t = 0.493 s, a node faster than c;
// roughness 7.9 MPa then): it may stop early, only its roughness, large or NaN, is read.
TEST(StressParticleSlopes, AtHEqualDxStandardSphBlowsUpWhereStressPointsStaySmooth) {
  const auto standard = run_bundled("slope_elastic_std", {"method.h_over_dx=1.0", "time.end_time=0.6"},
                                    "slope_elastic_std_h1", Completion::MayStopEarly);
  const double std_roughness = metric(standard.result.summary, "syy_roughness");
  for (const std::string sp : {"SP2", "SP3"}) {
    const auto run = run_bundled("slope_elastic_sp", {configuration(sp), "method.h_over_dx=1.0"}, "slope_h1_" + sp);
    const double roughness = metric(run.result.summary, "syy_roughness");
    std::printf("elastic slope h = dx, %s: syy roughness %.0f Pa at t = 2 s; Standard SPH %.3g Pa at t = 0.6 s\n",
                sp.c_str(), roughness, std_roughness);
    EXPECT_LT(roughness, 0.015 * rho_g_h) << sp;
    EXPECT_NEAR(run.probes["syy_x0_y5"].back(), -rho_g * 5.0, 0.05 * rho_g * 5.0) << sp;
    EXPECT_TRUE(!(std_roughness < 100 * roughness)) << sp;  // also true when Standard SPH is NaN
  }
}

// Viscoplastic slope (Section 5.3.2) with h = dx, Y = (1 - 0.1 t) Y0: failure = the first plastic
// strain at the node (1, 10) (its value interpolated from the stress-points), FoS = Y_f /
// (sqrt(3) rho g H), Eq. (5.2). Blanc (2011): 0.26 (t = 5.58 s), Taylor (1937): 0.25 (t = 5.75 s).
// Measured (CSPM on the stress divergence, cases/slope_viscoplastic_sp.toml): SP1 5.82 s, SP2 5.80 s,
// SP3 5.80 s, FoS 0.246-0.247; the nearest stress-point yields 0.18-0.28 s later. Standard SPH:
// 5.91 s at h = 0.8 dx (TestBundledCases), 0.28 s at h = dx (unstable at the top, as the thesis says
// Standard SPH fails early).
void expect_failure_in_the_thesis_window(const std::string& sp) {
  const auto run = run_bundled("slope_viscoplastic_sp", {configuration(sp)}, "slope_viscoplastic_" + sp);
  const double t_fail = metric(run.result.summary, "probe.eps_p_x1_y10.first_nonzero_time");
  const double t_point = metric(run.result.summary, "probe.eps_p_sp_x1_y10.first_nonzero_time");
  const double fos = (1 - 0.1 * t_fail) * 2e5 / (std::sqrt(3.0) * rho_g_h);
  std::printf(
      "viscoplastic slope %s: plastic strain at (1, 10) at t = %.3f s (nearest stress-point %.3f s), FoS %.3f\n",
      sp.c_str(), t_fail, t_point, fos);
  EXPECT_GT(t_fail, 5.4) << sp;
  EXPECT_LT(t_fail, 5.9) << sp;
  EXPECT_NEAR(fos, 0.255, 0.02) << sp;
  // It starts at the toe (the bottom-right corner yields first, Section 5.3.2), long before:
  // measured 1.04-1.12 s at (10, 0.5).
  EXPECT_LT(metric(run.result.summary, "probe.eps_p_x10_y0p5.first_nonzero_time"), t_fail - 3.0) << sp;
  EXPECT_EQ(run.result.summary.n_stress_points, sp == "SP1" ? 400u : sp == "SP2" ? 800u : 1200u);
}

TEST(StressParticleSlopes, ViscoplasticSp1FailsInTheThesisWindow) { expect_failure_in_the_thesis_window("SP1"); }
TEST(StressParticleSlopes, ViscoplasticSp2FailsInTheThesisWindow) { expect_failure_in_the_thesis_window("SP2"); }
TEST(StressParticleSlopes, ViscoplasticSp3FailsInTheThesisWindow) { expect_failure_in_the_thesis_window("SP3"); }

// Unstable at h = dx: the divergence check stops the run (measured: at t = 0.779 s, a node faster
// than c), so it may stop early; the first plastic strain at (1, 10), recorded before that, is all
// that is read.
TEST(StressParticleSlopes, ViscoplasticStandardSphWithHEqualDxFailsEarly) {
  const auto run = run_bundled("slope_viscoplastic_std", {"method.h_over_dx=1.0", "time.end_time=1.0"},
                               "slope_viscoplastic_std_h1", Completion::MayStopEarly);
  EXPECT_LT(metric(run.result.summary, "probe.eps_p_x1_y10.first_nonzero_time"), 1.0);  // measured 0.28 s
}

}  // namespace
