// [initial_stress] state = "geostatic" (solver/src/InitialStress.hpp) on a laterally confined
// elastic column (tests/data/geostatic_column.toml), whose exact equilibrium is the geostatic state
// sigma_yy = -rho g (H - y), sigma_xx = sigma_zz = K0 sigma_yy with K0 = nu / (1 - nu) (uniaxial
// strain), H = 2.0 m (the top nodes carry zero traction, so their sigma_yy is 0). Started from it
// the column must stay still; started stress-free it drops under its weight (the comparison that
// makes "still" mean something). Measured: |u| <= 5e-16 m/s (Standard SPH), 9e-6 m/s (SP2) against
// 0.13 m/s stress-free; sigma within 1e-9 (Standard SPH) and 3e-6 (SP2) of the formula at t = 0.2 s.

#include "BundledCaseRun.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace {

using spsph::test::run_case_file;

constexpr double rho_g = 2000 * 9.81, k0_elastic = 0.3 / 0.7;

std::string column() { return std::string(SPSPH_SOURCE_DIR) + "/tests/data/geostatic_column.toml"; }

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

double largest_magnitude(const std::vector<double>& v) {
  double m = 0;
  for (const double x : v) m = std::isnan(x) ? x : std::max(m, std::abs(x));
  return m;
}

const std::vector<std::string> geostatic = {"initial_stress.state=geostatic", "initial_stress.k0=0.42857142857142855",
                                            "initial_stress.surface=2.0"};
const std::vector<std::string> stress_particle = {"method.name=stress_particle_sph", "stress_points.approach=inside",
                                                  "stress_points.configuration=SP2"};

TEST(InitialStress, GeostaticStartIsTheStateAtT0) {
  // The default surface: half a spacing above the top node, 2.05 m. Standard SPH carries the stress
  // on the nodes: the t = 0 row is the formula itself.
  const auto run = run_case_file(
      column(), {"initial_stress.state=geostatic", "initial_stress.k0=0.42857142857142855", "time.end_time=2e-4"},
      "geostatic_t0");
  EXPECT_NEAR(run.probes["syy_mid"].front(), -rho_g * 1.05, 1e-9 * rho_g);
  EXPECT_NEAR(run.probes["sxx_mid"].front(), -k0_elastic * rho_g * 1.05, 1e-9 * rho_g);
  // Plane strain: the out-of-plane normal is horizontal too, sigma_zz = K0 sigma_v
  EXPECT_NEAR(run.probes["szz_mid"].front(), -k0_elastic * rho_g * 1.05, 1e-9 * rho_g);
}

TEST(InitialStress, JakysK0IsTheDefaultForDruckerPrager) {
  const auto run =
      run_case_file(column(),
                    {"initial_stress.state=geostatic", "material.model=drucker_prager", "material.cohesion=1e4",
                     "material.friction_angle=30.0", "material.dilatancy_angle=0.0", "time.end_time=2e-4"},
                    "geostatic_jaky");
  EXPECT_NEAR(run.probes["sxx_mid"].front() / run.probes["syy_mid"].front(), 0.5, 1e-12);  // 1 - sin 30 deg
}

TEST(InitialStress, ConfinedColumnStaysStillFromTheGeostaticState) {
  for (const bool sp : {false, true}) {
    SCOPED_TRACE(sp ? "Stress-Particle SP2" : "Standard SPH");
    const std::vector<std::string> method = sp ? stress_particle : std::vector<std::string>{};
    const auto still = run_case_file(column(), with(method, geostatic), sp ? "geostatic_sp" : "geostatic_std");
    const auto dropped = run_case_file(column(), method, sp ? "stress_free_sp" : "stress_free_std");
    const double moved = largest_magnitude(still.probes["uy_top"]), fell = largest_magnitude(dropped.probes["uy_top"]);
    std::printf("%s: largest |u_y| at the top over 0.2 s: %.3g m/s from the geostatic state, %.3g m/s stress-free\n",
                sp ? "SP2" : "Standard SPH", moved, fell);
    EXPECT_GT(fell, 0.05);          // the stress-free column drops (measured 0.13 m/s)
    EXPECT_LT(moved, 1e-3 * fell);  // the geostatic one stays still
    const double syy = still.probes["syy_mid"].back(), sxx = still.probes["sxx_mid"].back();
    EXPECT_NEAR(syy, -rho_g * 1.0, 1e-4 * rho_g);
    EXPECT_NEAR(sxx / syy, k0_elastic, 1e-4 * k0_elastic);
    // sigma_zz = nu (sigma_xx + sigma_yy) = K0 sigma_yy in uniaxial plane strain: the start holds it
    EXPECT_NEAR(still.probes["szz_mid"].back() / syy, k0_elastic, 1e-4 * k0_elastic);
  }
}

}  // namespace
