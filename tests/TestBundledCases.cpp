// The bundled cases of cases/, run through the same path as `spsph run` (parse, set up, run,
// write), with their results checked against the analytic solutions and the thesis's references:
//   bar1d_dyka1995_std      Standard SPH without AV departs from the analytic free-end velocity
//   bar1d_dyka1997_std_av   with AV, sigma_xx(0.035 m) follows the +/-98.95 MPa square wave
//   slope_elastic_std       sigma_yy along the left boundary vs lithostatic -rho g (10 - y)
//   slope_viscoplastic_std  failure time and factor of stability, Eq. (5.2)
//   bar1d_dyka1995_sp       Stress-Particle SPH (Dyka's scheme) against the same square wave

#include "BarAnalytic.hpp"
#include "BundledCaseRun.hpp"
#include "TestCommon.hpp"

#include <spsph/io/CaseFile.hpp>
#include <spsph/solver/RunCase.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

using spsph::test::metric;
using spsph::test::ProbeTable;
using spsph::test::run_bundled;
namespace fs = std::filesystem;

const spsph::test::BarAnalytic steel_bar{0.1333, -5.0, 7833, std::sqrt(200e9 / 7833)};

TEST(BundledCases, AllValidate) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(SPSPH_SOURCE_DIR) / "cases")) {
    if (entry.path().extension() != ".toml") continue;
    const auto config = spsph::io::parse_case_file(entry.path());
    EXPECT_GT(spsph::case_time_step(config), 0) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 4);
}

TEST(BundledCases, Bar1995StandardSphShowsTheTensileInstability) {
  const auto run = run_bundled("bar1d_dyka1995_std");
  const auto& t = run.probes["time"];
  const auto& u = run.probes["ux_x0"];
  const double switches[] = {6.596e-6, 46.166e-6, 59.356e-6, 98.927e-6};
  double error = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    bool near_switch = false;
    for (double s : switches) near_switch = near_switch || std::abs(t[k] - s) < 4e-6;
    if (!near_switch) error = std::max(error, std::abs(u[k] - steel_bar.velocity(0.0, t[k])));
  }
  // Measured: 3.0 m/s on a 5 m/s square wave (with AV at twice the resolution: 0.6 m/s).
  EXPECT_GT(error, 1.5);
  EXPECT_EQ(run.result.summary.steps, 300);
}

/// Times at which u(0, t) crosses -2.5 m/s (half-way between the plateaus) near each analytic
/// switch, linearly interpolated; NaN where there is no crossing within 6 us.
std::vector<double> free_end_switch_errors(const ProbeTable& p) {
  const auto& t = p["time"];
  const auto& u = p["ux_x0"];
  std::vector<double> errors;
  for (double s : {6.596e-6, 46.166e-6, 59.356e-6, 98.927e-6, 112.117e-6}) {
    double crossing = std::nan("");
    for (std::size_t k = 1; k < t.size() && std::isnan(crossing); ++k)
      if (std::abs(t[k] - s) < 6e-6 && (u[k - 1] + 2.5) * (u[k] + 2.5) <= 0)
        crossing = t[k - 1] + (t[k] - t[k - 1]) * (-2.5 - u[k - 1]) / (u[k] - u[k - 1]);
    errors.push_back(crossing - s);
  }
  return errors;
}

double free_end_rms_error(const ProbeTable& p) {
  const auto& t = p["time"];
  const auto& u = p["ux_x0"];
  double sum = 0;
  for (std::size_t k = 0; k < t.size(); ++k) sum += std::pow(u[k] - steel_bar.velocity(0.0, t[k]), 2);
  return std::sqrt(sum / static_cast<double>(t.size()));
}

// Dyka's 1D Stress-Particle scheme (41 nodes, 82 stress-points, no AV, positions fixed) against
// the same analytic free-end velocity as Standard SPH, over 120 us. What it achieves, measured:
// every switch of u(0, t) within 1.7 us (Standard SPH: 1.7 us), RMS error 1.34 m/s against
// Standard SPH's 1.44 m/s. It does NOT meet issue 4's "switch times within 1 us, plateaus within
// 5 %": both schemes ring by up to ~2 m/s behind each front, because at h = dx they share the same
// phase error at moderate wavenumbers (TestBarDispersion: omega/theta = 0.85 at k dx = 1); the
// stress-points differ at the shortest waves only (the zero-energy mode, TestStressParticleSph).
TEST(BundledCases, Bar1995StressParticleTracksTheSwitchesAndBeatsStandardSphOnRmsError) {
  const auto sp = run_bundled("bar1d_dyka1995_sp");
  const auto standard = run_bundled("bar1d_dyka1995_std");
  EXPECT_EQ(sp.result.summary.n_stress_points, 82u);
  EXPECT_EQ(sp.result.summary.steps, 300);
  for (double e : free_end_switch_errors(sp.probes)) {
    EXPECT_FALSE(std::isnan(e));
    EXPECT_LT(std::abs(e), 2e-6);
  }
  const double sp_rms = free_end_rms_error(sp.probes), std_rms = free_end_rms_error(standard.probes);
  EXPECT_LT(sp_rms, 0.95 * std_rms);  // measured 1.336 vs 1.443 m/s
  EXPECT_LT(sp_rms, 1.5);
  // Momentum: Standard SPH's symmetric pair sums keep the free bar's initial momentum (nodes 0..10
  // moving, the end node with half mass: 10.5 dx rho (-5 m/s)) to round-off. The node <->
  // stress-point sums have no reciprocal pair, so the stress-points do not conserve it exactly at
  // the free ends: measured drift 0.19 % after 120 us.
  const double dx = 0.1333 / 40, p0 = 10.5 * dx * 7833 * -5.0;
  EXPECT_NEAR(metric(standard.result.summary, "momentum_x"), p0, 1e-9 * std::abs(p0));
  EXPECT_NEAR(metric(sp.result.summary, "momentum_x"), p0, 5e-3 * std::abs(p0));
}

TEST(BundledCases, Bar1997WithArtificialViscosityFollowsTheSquareWave) {
  const auto run = run_bundled("bar1d_dyka1997_std_av");
  const auto& t = run.probes["time"];
  const auto& s = run.probes["sxx_x0035"];
  const double x = 0.035, plateau = 0.5 * steel_bar.rho * steel_bar.c * 5.0;
  for (double t_mid : {7e-6, 26e-6, 45.8e-6, 59.7e-6, 79e-6, 98.6e-6}) {
    double sum = 0;
    int count = 0;
    for (std::size_t k = 0; k < t.size(); ++k)
      if (std::abs(t[k] - t_mid) < 3e-6) sum += s[k], ++count;
    ASSERT_GT(count, 0);
    EXPECT_NEAR(sum / count, steel_bar.stress(x, t_mid), 0.1 * plateau) << "plateau at t = " << t_mid;
  }
  for (double t_switch : {13.522e-6, 39.239e-6, 52.430e-6, 66.283e-6, 92.0e-6}) {
    const double level = 0.5 * (steel_bar.stress(x, t_switch - 2e-6) + steel_bar.stress(x, t_switch + 2e-6));
    double crossing = -1;
    for (std::size_t k = 1; k < t.size() && crossing < 0; ++k) {
      if (std::abs(t[k] - t_switch) > 5e-6) continue;
      const double a = s[k - 1] - level, b = s[k] - level;
      if ((a <= 0 && b > 0) || (a >= 0 && b < 0)) crossing = t[k];
    }
    EXPECT_NEAR(crossing, t_switch, 3e-6) << "switch near t = " << t_switch;
  }
}

TEST(BundledCases, ElasticSlopeLeftBoundaryIsNearLithostatic) {
  const auto run = run_bundled("slope_elastic_std");
  const double rho_g = 2000 * 9.81;
  const std::map<std::string, double> depth_of = {
      {"syy_x0_y0", 10.0}, {"syy_x0_y2p5", 7.5}, {"syy_x0_y5", 5.0}, {"syy_x0_y7p5", 2.5}};
  for (const auto& [probe, depth] : depth_of) {
    const double syy = run.probes[probe].back();
    EXPECT_NEAR(syy, -rho_g * depth, 0.05 * rho_g * depth) << probe;  // measured within 3.2%
  }
  // At rest by t = 2 s (damping 50 1/s), top settled by about 1 cm.
  EXPECT_LT(metric(run.result.summary, "kinetic_energy"), 1e-6);
  EXPECT_NEAR(run.probes["disp_x0_y10"].back(), 0.0102, 0.002);
  EXPECT_DOUBLE_EQ(run.result.summary.final_time, 2.0);
}

TEST(BundledCases, ViscoplasticSlopeFailureTimeAndFactorOfStability) {
  const auto run = run_bundled("slope_viscoplastic_std");
  const double t_fail = metric(run.result.summary, "probe.eps_p_x1_y10.first_nonzero_time");
  ASSERT_FALSE(std::isnan(t_fail)) << "plastic strain never reached (1, 10)";
  // Eq. (5.2): FoS = Y_failure / (sqrt(3) rho g H), Y_failure = (1 - 0.1 t_f) Y0.
  const double fos = (1 - 0.1 * t_fail) * 2e5 / (std::sqrt(3.0) * 2000 * 9.81 * 10);
  // Thesis: Blanc (2011) 0.26 (t = 5.58 s), Taylor (1937) 0.25 (t = 5.75 s). Measured here:
  // t = 5.91 s, FoS = 0.241.
  EXPECT_GT(t_fail, 5.0);
  EXPECT_LT(t_fail, 6.5);
  EXPECT_NEAR(fos, 0.25, 0.03);
  EXPECT_NEAR(metric(run.result.summary, "probe.eps_p_x1_y10.strength_at_first_yield"), (1 - 0.1 * t_fail) * 2e5, 1e-6);
  // Plastic strain starts at the toe (bottom right) well before it reaches the crest.
  EXPECT_LT(metric(run.result.summary, "probe.eps_p_x10_y0p5.first_nonzero_time"), t_fail);
}

}  // namespace
