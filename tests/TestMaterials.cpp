// Constitutive models: linear elasticity (plane-strain D^e of Eq. (3.57), corrected), Drucker-Prager
// elastoplasticity (Eqs. (3.25)-(3.36), corrected) with the stress return of Section 4.3.1, and
// Perzyna / Von Mises viscoplasticity (Eq. (3.45)) with softening (3.27) and time reduction (5.1);
// plus the same results from inside a parallel_for on the default execution space.

#include "TestCommon.hpp"

#include <spsph/core/materials/DruckerPrager.hpp>
#include <spsph/core/materials/LinearElastic.hpp>
#include <spsph/core/materials/PerzynaVonMises.hpp>

#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace {

using spsph::DruckerPrager;
using spsph::LinearElastic;
using spsph::PerzynaVonMises;
using spsph::Real;
using spsph::SymTensor;

constexpr Real kPi = 3.14159265358979323846;

SymTensor tensor(Real xx, Real yy, Real zz, Real xy, Real yz, Real xz) {
  SymTensor t;
  t.xx = xx, t.yy = yy, t.zz = zz, t.xy = xy, t.yz = yz, t.xz = xz;
  return t;
}

Real norm(const SymTensor& t) { return std::sqrt(t.contract(t)); }

/// Every component of a equals b within tol.
void expect_tensor_near(const SymTensor& a, const SymTensor& b, Real tol) {
  EXPECT_NEAR(a.xx, b.xx, tol);
  EXPECT_NEAR(a.yy, b.yy, tol);
  EXPECT_NEAR(a.zz, b.zz, tol);
  EXPECT_NEAR(a.xy, b.xy, tol);
  EXPECT_NEAR(a.yz, b.yz, tol);
  EXPECT_NEAR(a.xz, b.xz, tol);
}

/// A deterministic random tensor with components in [-1, 1).
SymTensor random_tensor(spsph::test::Random& rng) {
  auto u = [&] { return 2 * rng.uniform() - 1; };
  const Real xx = u(), yy = u(), zz = u(), xy = u(), yz = u(), xz = u();
  return tensor(xx, yy, zz, xy, yz, xz);
}

/// validate() throws std::invalid_argument whose message contains every one of the pieces.
template <class Model>
void expect_invalid(const Model& m, const std::vector<std::string>& pieces) {
  try {
    m.validate();
    ADD_FAILURE() << "validate() accepted an invalid model (expected: " << pieces.front() << ")";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    for (const auto& piece : pieces) EXPECT_NE(what.find(piece), std::string::npos) << what;
  }
}

LinearElastic slope_elastic() {  // Table 5.1
  LinearElastic e;
  e.young_modulus = 8e7;
  e.poisson_ratio = 0.3;
  return e;
}

DruckerPrager bui_soil(Real cohesion, Real dilatancy_deg = 0) {  // Table 5.3 (nu assumed 0.3)
  DruckerPrager dp;
  dp.elastic.young_modulus = 1.8e6;
  dp.elastic.poisson_ratio = 0.3;
  dp.cohesion = cohesion;
  dp.friction_angle = 25 * kPi / 180;
  dp.dilatancy_angle = dilatancy_deg * kPi / 180;
  return dp;
}

PerzynaVonMises slope_perzyna() {  // Table 5.1
  PerzynaVonMises p;
  p.elastic = slope_elastic();
  p.yield_stress = 2e5;
  p.fluidity = 2;
  p.rate_exponent = 1;
  return p;
}

// ---- linear elasticity ----------------------------------------------------------------------------

TEST(LinearElastic, ModuliFromYoungAndPoisson) {
  const LinearElastic e = slope_elastic();
  EXPECT_NEAR(e.shear_modulus(), 8e7 / 2.6, 1e-6);
  EXPECT_NEAR(e.bulk_modulus(), 8e7 / 1.2, 1e-6);
  EXPECT_NEAR(e.lame_lambda(), 8e7 * 0.3 / (1.3 * 0.4), 1e-6);
  EXPECT_NEAR(e.lame_lambda() + 2 * e.shear_modulus() / 3, e.bulk_modulus(), 1e-6);
}

TEST(LinearElastic, PlaneStrainMatrixHasCorrectedPrefactor) {
  // Eq. (3.57) with E / ((1 + nu)(1 - 2 nu)): columns for eps_xx, eps_yy and engineering shear.
  const LinearElastic e = slope_elastic();
  const Real E = 8e7, nu = 0.3, pre = E / ((1 + nu) * (1 - 2 * nu));
  const SymTensor col_xx = e.elastic_stress_rate(tensor(1, 0, 0, 0, 0, 0));
  EXPECT_NEAR(col_xx.xx, pre * (1 - nu), 1e-6);
  EXPECT_NEAR(col_xx.yy, pre * nu, 1e-6);
  EXPECT_NEAR(col_xx.zz, pre * nu, 1e-6);
  EXPECT_EQ(col_xx.xy, 0);
  const SymTensor col_yy = e.elastic_stress_rate(tensor(0, 1, 0, 0, 0, 0));
  EXPECT_NEAR(col_yy.xx, pre * nu, 1e-6);
  EXPECT_NEAR(col_yy.yy, pre * (1 - nu), 1e-6);
  EXPECT_NEAR(col_yy.zz, pre * nu, 1e-6);
  // Engineering shear strain rate gamma_xy = 1 is the tensor component eps_xy = 1/2; the entry is
  // pre (1 - 2 nu) / 2 = G.
  const SymTensor col_xy = e.elastic_stress_rate(tensor(0, 0, 0, 0.5, 0, 0));
  EXPECT_NEAR(col_xy.xy, pre * (1 - 2 * nu) / 2, 1e-6);
  EXPECT_NEAR(col_xy.xy, e.shear_modulus(), 1e-6);
  EXPECT_EQ(col_xy.xx, 0);
  EXPECT_EQ(col_xy.yy, 0);
  EXPECT_EQ(col_xy.zz, 0);
  // The printed (wrong) prefactor E / ((1 + nu)(1 - nu)) would give 0.7 E / 1.04 for the xx entry.
  EXPECT_GT(std::abs(col_xx.xx - E * (1 - nu) / ((1 + nu) * (1 - nu))), 1e6);
}

TEST(LinearElastic, PlaneStrainSigmaZzIsNuTimesInPlaneSum) {
  const LinearElastic e = slope_elastic();
  spsph::test::Random rng(7);
  for (int k = 0; k < 20; ++k) {
    SymTensor rate = random_tensor(rng);
    rate.zz = rate.yz = rate.xz = 0;  // plane strain
    const SymTensor s = e.elastic_stress_rate(rate);
    EXPECT_NEAR(s.zz, 0.3 * (s.xx + s.yy), 1e-7 * 8e7);
    EXPECT_EQ(s.yz, 0);
    EXPECT_EQ(s.xz, 0);
  }
}

TEST(LinearElastic, UniaxialStress) {
  const LinearElastic e = slope_elastic();
  EXPECT_DOUBLE_EQ(e.uniaxial_stress_rate(1e-3), 8e4);
  // The 3D law reproduces uniaxial stress for the strain rate (1, -nu, -nu).
  const SymTensor s = e.elastic_stress_rate(tensor(1e-3, -0.3e-3, -0.3e-3, 0, 0, 0));
  EXPECT_NEAR(s.xx, 8e4, 1e-7);
  EXPECT_NEAR(s.yy, 0, 1e-7);
  EXPECT_NEAR(s.zz, 0, 1e-7);
  // And hydrostatic strain rate e gives 3 K e on each normal component.
  const SymTensor p = e.elastic_stress_rate(tensor(1e-3, 1e-3, 1e-3, 0, 0, 0));
  EXPECT_NEAR(p.xx, 3 * e.bulk_modulus() * 1e-3, 1e-7);
}

TEST(LinearElastic, StressRateIsElasticAndReturnIsIdentity) {
  const LinearElastic e = slope_elastic();
  const SymTensor eps = tensor(1e-3, -2e-3, 0, 5e-4, 0, 0), sigma = tensor(1e9, -3e9, 2e8, 7e8, 1, 2);
  Real plastic_rate = -1;
  const SymTensor r = e.stress_rate(eps, sigma, 0.1, 3.0, plastic_rate);
  expect_tensor_near(r, e.elastic_stress_rate(eps), 0);
  EXPECT_EQ(plastic_rate, 0);
  expect_tensor_near(e.return_to_yield_surface(sigma, 0.1, 3.0), sigma, 0);
}

TEST(LinearElastic, SoundSpeedIsSqrtEOverRho) {
  LinearElastic steel;
  steel.young_modulus = 200e9;
  steel.poisson_ratio = 0.3;
  EXPECT_NEAR(steel.sound_speed(7833), 5053.02, 0.005);        // thesis Section 5.2
  EXPECT_NEAR(slope_elastic().sound_speed(2000), 200, 1e-12);  // thesis Section 5.4
}

TEST(LinearElastic, ValidateNamesTheParameter) {
  EXPECT_NO_THROW(slope_elastic().validate());
  LinearElastic e = slope_elastic();
  e.poisson_ratio = 0.5;
  try {
    e.validate();
    ADD_FAILURE() << "accepted nu = 0.5";
  } catch (const std::invalid_argument& ex) {
    EXPECT_EQ(std::string(ex.what()), "poisson_ratio must be in (-1, 0.5) (got 0.5)");
  }
  e.poisson_ratio = -1;
  expect_invalid(e, {"poisson_ratio", "got -1"});
  e = slope_elastic();
  e.young_modulus = 0;
  expect_invalid(e, {"young_modulus", "> 0", "got 0"});
  e.young_modulus = std::nan("");
  expect_invalid(e, {"young_modulus"});
  expect_invalid(LinearElastic{}, {"young_modulus"});
}

// ---- Drucker-Prager -----------------------------------------------------------------------------

/// A stress with mean stress p and deviatoric direction from `direction`, scaled onto the yield
/// surface of dp (times `factor` in sqrt(J2)).
SymTensor stress_on_surface(const DruckerPrager& dp, Real p, SymTensor direction, Real factor = 1) {
  const SymTensor d = direction.deviator();
  const Real radius = dp.k_c() - dp.alpha_phi() * 3 * p;
  SymTensor s = (factor * radius / std::sqrt(d.j2())) * d;
  s.xx += p, s.yy += p, s.zz += p;
  return s;
}

/// df = df/dsigma : sigma_dot with df/dsigma = s / (2 sqrt(J2)) + alpha_phi I.
Real yield_rate(const DruckerPrager& dp, const SymTensor& sigma, const SymTensor& sigma_dot) {
  const SymTensor s = sigma.deviator();
  return s.contract(sigma_dot) / (2 * std::sqrt(sigma.j2())) + dp.alpha_phi() * sigma_dot.trace();
}

TEST(DruckerPrager, ConstantsArePlaneStrainMatch) {
  // Eq. (3.26) for phi = 25 deg, c = 5 kPa (spec: 0.13686 and 4402.4 Pa).
  const DruckerPrager dp = bui_soil(5000);
  EXPECT_NEAR(dp.alpha_phi(), 0.13686, 5e-6);
  EXPECT_NEAR(dp.k_c(), 4402.4, 0.05);
  const Real t = std::tan(25 * kPi / 180);
  EXPECT_NEAR(dp.alpha_phi(), t / std::sqrt(9 + 12 * t * t), 1e-15);
  EXPECT_NEAR(dp.k_c(), 3 * 5000 / std::sqrt(9 + 12 * t * t), 1e-10);
  EXPECT_EQ(bui_soil(0).k_c(), 0);
  // f of Eq. (3.25) for a hydrostatic stress: alpha I1 - k_c.
  EXPECT_NEAR(dp.yield_function(tensor(-1e4, -1e4, -1e4, 0, 0, 0)), -3e4 * dp.alpha_phi() - dp.k_c(), 1e-9);
}

TEST(DruckerPrager, ForwardsElasticProperties) {
  const DruckerPrager dp = bui_soil(5000);
  EXPECT_EQ(dp.shear_modulus(), dp.elastic.shear_modulus());
  EXPECT_EQ(dp.bulk_modulus(), dp.elastic.bulk_modulus());
  EXPECT_EQ(dp.lame_lambda(), dp.elastic.lame_lambda());
  EXPECT_NEAR(dp.sound_speed(1850), std::sqrt(1.8e6 / 1850), 1e-12);
  EXPECT_EQ(dp.uniaxial_stress_rate(2e-3), 1.8e6 * 2e-3);
}

TEST(DruckerPrager, ElasticInsideTheCone) {
  const DruckerPrager dp = bui_soil(5000);
  spsph::test::Random rng(11);
  for (int k = 0; k < 10; ++k) {
    const SymTensor sigma = stress_on_surface(dp, -2e4, random_tensor(rng), 0.9);
    ASSERT_LT(dp.yield_function(sigma), 0);
    const SymTensor eps = 1e-2 * random_tensor(rng);
    Real plastic_rate = -1;
    const SymTensor r = dp.stress_rate(eps, sigma, 0, 0, plastic_rate);
    EXPECT_EQ(plastic_rate, 0);
    expect_tensor_near(r, dp.elastic_stress_rate(eps), 0);
  }
}

TEST(DruckerPrager, LoadingOnTheSurfaceStaysOnIt) {
  // Consistency, Eq. (3.31): df/dsigma : sigma_dot = 0 under plastic loading, for psi = 0 and psi > 0.
  for (const Real psi_deg : {0.0, 10.0, 25.0}) {
    const DruckerPrager dp = bui_soil(5000, psi_deg);
    spsph::test::Random rng(13);
    for (int k = 0; k < 20; ++k) {
      const SymTensor direction = random_tensor(rng);
      const SymTensor sigma = stress_on_surface(dp, -3e4 * rng.uniform(), direction);
      ASSERT_NEAR(dp.yield_function(sigma), 0, 1e-11 * dp.k_c());
      // Load along the deviator plus some noise and volume change.
      const SymTensor eps = 1e-3 * sigma.deviator() * (1 / std::sqrt(sigma.j2())) + 2e-4 * random_tensor(rng);
      const SymTensor elastic = dp.elastic_stress_rate(eps);
      const Real df_elastic = yield_rate(dp, sigma, elastic);
      ASSERT_GT(df_elastic, 0);
      Real plastic_rate = 0;
      const SymTensor r = dp.stress_rate(eps, sigma, 0, 0, plastic_rate);
      EXPECT_GT(plastic_rate, 0) << "psi = " << psi_deg;
      EXPECT_NEAR(yield_rate(dp, sigma, r), 0, 1e-10 * df_elastic) << "psi = " << psi_deg;
    }
  }
}

TEST(DruckerPrager, PlasticStressRateIsElasticLawAppliedToFlowRule) {
  // Eq. (3.35) equals D^e : (eps_dot - lambda_dot dg/dsigma) with g of Eq. (3.34), and the
  // equivalent plastic strain rate is lambda_dot / sqrt(3) (corrected Eq. (3.28)); lambda_dot from
  // Eq. (3.36) with K in the first term.
  for (const Real psi_deg : {0.0, 15.0}) {
    const DruckerPrager dp = bui_soil(5000, psi_deg);
    const Real G = dp.shear_modulus(), K = dp.bulk_modulus(), a = dp.alpha_phi();
    const Real sin_psi = std::sin(psi_deg * kPi / 180);
    const SymTensor sigma = stress_on_surface(dp, -1e4, tensor(1, -0.5, 0.2, 0.7, 0.1, -0.3));
    const SymTensor eps = tensor(3e-3, -1e-3, 5e-4, 2e-3, 4e-4, -1e-3);
    const SymTensor s = sigma.deviator();
    const Real sqrt_j2 = std::sqrt(sigma.j2());
    const Real lambda_dot = (3 * a * K * eps.trace() + G / sqrt_j2 * s.contract(eps)) / (27 * a * K * sin_psi + G);
    ASSERT_GT(lambda_dot, 0);
    Real plastic_rate = 0;
    const SymTensor r = dp.stress_rate(eps, sigma, 0, 0, plastic_rate);
    EXPECT_NEAR(plastic_rate, lambda_dot / std::sqrt(3.0), 1e-12 * lambda_dot);
    const SymTensor dg = (1 / (2 * sqrt_j2)) * s + 3 * sin_psi * spsph::identity_tensor();
    expect_tensor_near(r, dp.elastic_stress_rate(eps - lambda_dot * dg), 1e-9 * norm(dp.elastic_stress_rate(eps)));
  }
}

TEST(DruckerPrager, UnloadingFromTheSurfaceIsElastic) {
  const DruckerPrager dp = bui_soil(5000);
  const SymTensor sigma = stress_on_surface(dp, -1e4, tensor(1, -0.5, 0.2, 0.7, 0, 0));
  const SymTensor eps = -1e-3 * sigma.deviator();  // shrinks the deviator
  Real plastic_rate = -1;
  const SymTensor r = dp.stress_rate(eps, sigma, 0, 0, plastic_rate);
  EXPECT_EQ(plastic_rate, 0);
  expect_tensor_near(r, dp.elastic_stress_rate(eps), 0);
  EXPECT_LT(yield_rate(dp, sigma, r), 0);
}

TEST(DruckerPrager, ZeroDilatancyFlowHasNoVolumetricPart) {
  const DruckerPrager dp = bui_soil(5000, 0);
  const SymTensor sigma = stress_on_surface(dp, -1e4, tensor(0.3, -1, 0.4, 0.2, 0, 0));
  const SymTensor eps = tensor(2e-3, -3e-3, 0, 1e-3, 0, 0);  // plane strain, volume change -1e-3
  Real plastic_rate = 0;
  const SymTensor r = dp.stress_rate(eps, sigma, 0, 0, plastic_rate);
  ASSERT_GT(plastic_rate, 0);
  const SymTensor elastic = dp.elastic_stress_rate(eps);
  EXPECT_NEAR(r.trace(), elastic.trace(), 1e-9 * std::abs(elastic.trace()));
  EXPECT_NEAR(r.trace(), 3 * dp.bulk_modulus() * eps.trace(), 1e-9 * std::abs(elastic.trace()));
  // The plastic correction is along -s (it reduces the deviator).
  EXPECT_LT((r - elastic).contract(sigma.deviator()), 0);
}

TEST(DruckerPrager, DilatancyReducesMeanStressRate) {
  // psi > 0: plastic volume increase lambda_dot 9 sin(psi), so tr(sigma_dot) drops by 27 K sin(psi) lambda_dot.
  const DruckerPrager dp = bui_soil(5000, 20);
  const SymTensor sigma = stress_on_surface(dp, -1e4, tensor(0.3, -1, 0.4, 0.2, 0, 0));
  const SymTensor eps = tensor(2e-3, -3e-3, 0, 1e-3, 0, 0);
  Real plastic_rate = 0;
  const SymTensor r = dp.stress_rate(eps, sigma, 0, 0, plastic_rate);
  const Real lambda_dot = std::sqrt(3.0) * plastic_rate;
  const Real expected =
      3 * dp.bulk_modulus() * eps.trace() - 27 * dp.bulk_modulus() * std::sin(20 * kPi / 180) * lambda_dot;
  EXPECT_LT(r.trace(), dp.elastic_stress_rate(eps).trace());
  EXPECT_NEAR(r.trace(), expected, 1e-9 * std::abs(expected));
}

TEST(DruckerPrager, StressAtTheApexGivesFiniteElasticRate) {
  const DruckerPrager dp = bui_soil(0);  // apex at zero stress
  Real plastic_rate = -1;
  const SymTensor eps = tensor(1e-3, -2e-3, 0, 1e-3, 0, 0);
  const SymTensor r = dp.stress_rate(eps, SymTensor{}, 0, 0, plastic_rate);
  EXPECT_EQ(plastic_rate, 0);
  expect_tensor_near(r, dp.elastic_stress_rate(eps), 0);
}

TEST(DruckerPrager, ReturnMappingScalesOutsideStressOntoSurface) {
  const DruckerPrager dp = bui_soil(5000);
  spsph::test::Random rng(17);
  for (int k = 0; k < 20; ++k) {
    const Real p = -4e4 * rng.uniform() + 1e3;  // includes slightly tensile mean stress below the apex
    const SymTensor direction = random_tensor(rng);
    const SymTensor on = stress_on_surface(dp, p, direction);
    const SymTensor outside = stress_on_surface(dp, p, direction, 1.7);
    ASSERT_GT(dp.yield_function(outside), 0);
    const SymTensor back = dp.return_to_yield_surface(outside, 0, 0);
    const Real scale = std::sqrt(back.j2()) + dp.alpha_phi() * std::abs(back.trace()) + dp.k_c();
    EXPECT_NEAR(dp.yield_function(back), 0, 1e-10 * scale);
    EXPECT_NEAR(back.trace(), outside.trace(), 1e-10 * scale);  // I1 kept, Eqs. (4.57)-(4.59)
    expect_tensor_near(back, on, 1e-10 * scale);                // deviator scaled by r_sigma = 1/1.7
  }
}

TEST(DruckerPrager, ReturnMappingLeavesAdmissibleStressUnchanged) {
  const DruckerPrager dp = bui_soil(5000);
  spsph::test::Random rng(19);
  for (int k = 0; k < 20; ++k) {
    const SymTensor inside = stress_on_surface(dp, -4e4 * rng.uniform(), random_tensor(rng), 0.99 * rng.uniform());
    ASSERT_LT(dp.yield_function(inside), 0);
    const SymTensor back = dp.return_to_yield_surface(inside, 0, 0);
    expect_tensor_near(back, inside, 0);
  }
}

TEST(DruckerPrager, TensionBeyondTheApexIsShiftedToApex) {
  const DruckerPrager dp = bui_soil(5000);
  const Real apex_i1 = dp.k_c() / dp.alpha_phi();  // 32167 Pa
  const SymTensor sigma = tensor(2e4, 1.5e4, 8e3, 3e3, 0, 0);
  ASSERT_GT(sigma.trace(), apex_i1);  // Eq. (4.52) holds
  // Eqs. (4.53)-(4.54) (sigma_zz shifted too): I1 moved to the apex, deviator unchanged.
  const SymTensor shifted = dp.tension_cracking(sigma);
  const Real shift = (sigma.trace() - apex_i1) / 3;
  EXPECT_NEAR(shifted.xx, sigma.xx - shift, 1e-9);
  EXPECT_NEAR(shifted.yy, sigma.yy - shift, 1e-9);
  EXPECT_NEAR(shifted.zz, sigma.zz - shift, 1e-9);
  EXPECT_EQ(shifted.xy, sigma.xy);
  EXPECT_NEAR(shifted.trace(), apex_i1, 1e-9);
  // Then Eq. (4.56) gives r_sigma = 0: the full return ends at the apex, (k_c / (3 alpha)) I.
  const SymTensor back = dp.return_to_yield_surface(sigma, 0, 0);
  expect_tensor_near(back, (apex_i1 / 3) * spsph::identity_tensor(), 1e-9);
  EXPECT_NEAR(dp.yield_function(back), 0, 1e-9);
  // Below the apex, tension cracking does nothing.
  const SymTensor mild = tensor(1e4, 5e3, 2e3, 9e3, 0, 0);
  expect_tensor_near(dp.tension_cracking(mild), mild, 0);
}

TEST(DruckerPrager, CohesionlessTensionReturnsToZeroStress) {
  const DruckerPrager dp = bui_soil(0);
  const SymTensor back = dp.return_to_yield_surface(tensor(100, -20, 5, 40, 1, 2), 0, 0);
  expect_tensor_near(back, SymTensor{}, 1e-12);
  // Pure compression with a large deviator: scaled to sqrt(J2) = -alpha I1.
  const SymTensor c = dp.return_to_yield_surface(tensor(-100, -300, -200, 150, 0, 0), 0, 0);
  EXPECT_NEAR(std::sqrt(c.j2()), -dp.alpha_phi() * c.trace(), 1e-10 * 600);
  EXPECT_NEAR(c.trace(), -600, 1e-10);
}

TEST(DruckerPrager, ValidateNamesTheParameter) {
  EXPECT_NO_THROW(bui_soil(5000).validate());
  EXPECT_NO_THROW(bui_soil(0, 25).validate());
  DruckerPrager dp = bui_soil(-1);
  expect_invalid(dp, {"cohesion", ">= 0", "got -1"});
  dp = bui_soil(5000);
  dp.friction_angle = kPi / 2;
  expect_invalid(dp, {"friction_angle", "[0, pi/2)"});
  dp.friction_angle = -0.1;
  expect_invalid(dp, {"friction_angle"});
  dp = bui_soil(5000, 26);
  expect_invalid(dp, {"dilatancy_angle", "friction_angle"});
  dp = bui_soil(5000);
  dp.elastic.poisson_ratio = 0.5;
  expect_invalid(dp, {"poisson_ratio"});
}

// ---- Perzyna / Von Mises ------------------------------------------------------------------------

/// Pure shear sigma_xy = tau with sqrt(3 J2) = ratio * f_c, on top of a hydrostatic stress p.
SymTensor pure_shear(Real fc, Real ratio, Real p = 0) {
  const Real tau = ratio * fc / std::sqrt(3.0);
  return tensor(p, p, p, tau, 0, 0);
}

TEST(PerzynaVonMises, ElasticBelowYield) {
  const PerzynaVonMises m = slope_perzyna();
  const SymTensor eps = tensor(1e-3, -2e-3, 0, 4e-4, 0, 0);
  for (const Real ratio : {0.0, 0.5, 0.999}) {
    Real plastic_rate = -1;
    const SymTensor r = m.stress_rate(eps, pure_shear(2e5, ratio, -5e5), 0, 0, plastic_rate);
    EXPECT_EQ(plastic_rate, 0) << ratio;
    expect_tensor_near(r, m.elastic_stress_rate(eps), 0);
  }
}

TEST(PerzynaVonMises, PureShearRelaxesAtAnalyticRate) {
  // sqrt(3 J2) = 1.5 f_c: phi = 0.5, eps_bar_dot^p = gamma phi = 1 1/s;
  // eps_dot^vp_xy = gamma phi (3/2) tau / sqrt(3 J2) = sqrt(3)/2, sigma_dot_xy = -2 G sqrt(3)/2.
  const PerzynaVonMises m = slope_perzyna();
  const Real G = m.shear_modulus();
  const SymTensor sigma = pure_shear(2e5, 1.5, -1e5);
  Real plastic_rate = 0;
  const SymTensor r = m.stress_rate(SymTensor{}, sigma, 0, 0, plastic_rate);
  EXPECT_NEAR(plastic_rate, 1.0, 1e-14);
  EXPECT_NEAR(r.xy, -std::sqrt(3.0) * G, 1e-8 * G);
  EXPECT_NEAR(r.xx, 0, 1e-8);
  EXPECT_NEAR(r.yy, 0, 1e-8);
  EXPECT_NEAR(r.zz, 0, 1e-8);
  // With a strain rate the elastic part adds on.
  const SymTensor eps = tensor(1e-3, -1e-3, 0, 2e-3, 0, 0);
  const SymTensor r2 = m.stress_rate(eps, sigma, 0, 0, plastic_rate);
  const SymTensor expected = m.elastic_stress_rate(eps) + tensor(0, 0, 0, -std::sqrt(3.0) * G, 0, 0);
  expect_tensor_near(r2, expected, 1e-8 * G);
}

TEST(PerzynaVonMises, RateExponentAppliesToOverstress) {
  PerzynaVonMises m = slope_perzyna();
  m.rate_exponent = 2;
  Real plastic_rate = 0;
  m.stress_rate(SymTensor{}, pure_shear(2e5, 1.5), 0, 0, plastic_rate);
  EXPECT_NEAR(plastic_rate, 2 * 0.25, 1e-14);  // gamma (0.5)^2
  m.rate_exponent = 0.5;
  m.stress_rate(SymTensor{}, pure_shear(2e5, 1.5), 0, 0, plastic_rate);
  EXPECT_NEAR(plastic_rate, 2 * std::sqrt(0.5), 1e-14);
}

TEST(PerzynaVonMises, GeneralOverstressRelaxesAgainstDeviator) {
  const PerzynaVonMises m = slope_perzyna();
  spsph::test::Random rng(23);
  for (int k = 0; k < 20; ++k) {
    SymTensor sigma = 1e6 * random_tensor(rng);
    const Real q = std::sqrt(3 * sigma.j2());
    if (q <= 2e5) continue;
    Real plastic_rate = 0;
    const SymTensor r = m.stress_rate(SymTensor{}, sigma, 0, 0, plastic_rate);
    const Real phi = (q - 2e5) / 2e5;
    EXPECT_NEAR(plastic_rate, 2 * phi, 1e-12 * phi);
    // sigma_dot = -2 G gamma phi (3/2) s / q: deviatoric and along -s.
    const SymTensor s = sigma.deviator();
    expect_tensor_near(r, (-2 * m.shear_modulus() * 2 * phi * 1.5 / q) * s, 1e-9 * norm(r));
    EXPECT_NEAR(r.trace(), 0, 1e-9 * norm(r));
    EXPECT_LT(r.contract(s), 0);
  }
}

TEST(PerzynaVonMises, SofteningLowersStrength) {
  // Table 5.2: Y0 = 5e5 Pa, H = -8e6 Pa: f_c = Y0 + H eps_p (Eq. (3.27)).
  PerzynaVonMises m = slope_perzyna();
  m.yield_stress = 5e5;
  m.softening_modulus = -8e6;
  m.fluidity = 50;
  EXPECT_DOUBLE_EQ(m.strength(0, 0), 5e5);
  EXPECT_NEAR(m.strength(0.01, 0), 4.2e5, 1e-9);
  EXPECT_NEAR(m.strength(0.05, 0), 1e5, 1e-9);
  // The same stress flows faster once softened: sqrt(3 J2) = 6e5.
  const SymTensor sigma = pure_shear(5e5, 1.2);
  Real fresh = 0, softened = 0;
  m.stress_rate(SymTensor{}, sigma, 0, 0, fresh);
  m.stress_rate(SymTensor{}, sigma, 0.01, 0, softened);
  EXPECT_NEAR(fresh, 50 * (6e5 - 5e5) / 5e5, 1e-9);
  EXPECT_NEAR(softened, 50 * (6e5 - 4.2e5) / 4.2e5, 1e-9);
  // Hardening (H > 0) raises it.
  m.softening_modulus = 1e7;
  EXPECT_NEAR(m.strength(0.01, 0), 6e5, 1e-9);
}

TEST(PerzynaVonMises, TimeReductionLowersStrength) {
  // Eq. (5.1): Y = (1 - 0.1 t) Y0; combined with softening as (1 - a t)(Y0 + H eps_p).
  PerzynaVonMises m = slope_perzyna();
  m.strength_reduction_rate = 0.1;
  EXPECT_NEAR(m.strength(0, 5), 1e5, 1e-9);
  EXPECT_NEAR(m.strength(0, 5.58), 2e5 * 0.442, 1e-9);
  m.softening_modulus = -1e6;
  EXPECT_NEAR(m.strength(0.05, 2), 0.8 * (2e5 - 5e4), 1e-9);
  // A stress elastic at t = 0 flows once the strength has dropped below it.
  const SymTensor sigma = pure_shear(2e5, 0.8);
  Real early = -1, late = -1;
  m.stress_rate(SymTensor{}, sigma, 0, 0, early);
  m.stress_rate(SymTensor{}, sigma, 0, 5, late);
  EXPECT_EQ(early, 0);
  EXPECT_NEAR(late, 2 * (1.6e5 - 1e5) / 1e5, 1e-9);
  EXPECT_NEAR(m.yield_function(sigma, 0, 5), 1.6e5 - 1e5, 1e-9);
}

TEST(PerzynaVonMises, StrengthIsFlooredPositive) {
  PerzynaVonMises m = slope_perzyna();
  m.softening_modulus = -8e6;
  m.strength_reduction_rate = 0.1;
  const Real floor = m.strength_floor_fraction * m.yield_stress;
  EXPECT_EQ(m.strength(0.1, 0), floor);  // Y0 + H eps_p < 0
  EXPECT_EQ(m.strength(0, 12), floor);   // 1 - a t < 0
  EXPECT_GT(floor, 0);
  Real plastic_rate = 0;
  const SymTensor r = m.stress_rate(SymTensor{}, pure_shear(2e5, 1), 0.1, 0, plastic_rate);
  EXPECT_TRUE(std::isfinite(plastic_rate));
  EXPECT_NEAR(plastic_rate, 2 * (2e5 - floor) / floor, 1e-6 * plastic_rate);
  EXPECT_TRUE(std::isfinite(r.xy));
}

TEST(PerzynaVonMises, ResidualStrengthEndsSoftening) {
  PerzynaVonMises m = slope_perzyna();  // Table 5.2's softening, a residual 5 % of Y0
  m.yield_stress = 5e5;
  m.softening_modulus = -8e6;
  m.fluidity = 50;
  m.residual_yield_stress = 2.5e4;
  EXPECT_NEAR(m.strength(0.01, 0), 4.2e5, 1e-9);  // above the residual: Eq. (3.27) as before
  EXPECT_EQ(m.strength(0.06, 0), 2.5e4);          // Y0 + H eps_p = 2e4 < Y_res
  EXPECT_EQ(m.strength(1.0, 0), 2.5e4);
  EXPECT_NO_THROW(m.validate());
  m.residual_yield_stress = 6e5;  // above Y0
  expect_invalid(m, {"residual_yield_stress"});
  m.residual_yield_stress = -1;
  expect_invalid(m, {"residual_yield_stress"});
}

// The bound the case check enforces. With f_c fixed (at the residual strength) an overstress
// relaxes at the rate 3 G gamma / f_c (z = -3 G gamma dt / f_c per step); RK4 on the model's own
// stress rate then stays bounded for any overstress while f_c >= min_stable_strength(dt) (z >= -2.78),
// and below it a large overstress grows without limit. (The Macaulay bracket makes small overstresses
// survive somewhat larger |z|: an overstress of 10 f_c blows up from |z| = 3.05, 3 f_c from 3.7, 0.5 f_c
// from 8; the bound is the limit for any overstress.)
TEST(PerzynaVonMises, MinStableStrengthIsRk4sLimit) {
  PerzynaVonMises m = slope_perzyna();
  m.elastic.young_modulus = 8e7;  // Table 5.2
  m.yield_stress = 5e5;
  m.softening_modulus = -8e6;
  m.fluidity = 50;
  const Real dt = 1e-5;
  const Real bound = m.min_stable_strength(dt);
  EXPECT_NEAR(bound, 3 * (8e7 / 2.6) * 50 * dt / 2.78, 1e-6);  // 1.66e4 Pa
  // q / f_c after `steps` RK4 steps of pure relaxation (no straining) from q = (1 + overstress) f_c.
  const auto relaxed = [&](Real fc, Real overstress, int steps) {
    m.residual_yield_stress = fc;
    SymTensor sigma = pure_shear(fc, 1 + overstress);
    const Real eps_p = 1.0;  // fully softened: f_c = the residual
    const auto rate = [&](const SymTensor& s) {
      Real plastic_rate = 0;
      return m.stress_rate(SymTensor{}, s, eps_p, 0, plastic_rate);
    };
    for (int n = 0; n < steps; ++n) {
      const SymTensor k1 = rate(sigma), k2 = rate(sigma + (dt / 2) * k1), k3 = rate(sigma + (dt / 2) * k2),
                      k4 = rate(sigma + dt * k3);
      sigma = sigma + (dt / 6) * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    return std::sqrt(3 * sigma.j2()) / fc;
  };
  for (const Real overstress : {0.5, 10.0, 100.0}) {
    SCOPED_TRACE(overstress);
    EXPECT_LE(relaxed(1.05 * bound, overstress, 50), 1 + overstress);  // bounded, relaxing
    EXPECT_GE(relaxed(1.05 * bound, overstress, 50), 0.3);             // and no collapse to zero
  }
  EXPECT_GT(relaxed(bound * 2.78 / 3.2, 10.0, 30), 1e3);  // z = -3.2: an overstress of 10 f_c blows up
  EXPECT_GT(relaxed(bound * 2.78 / 4.0, 3.0, 30), 1e3);   // z = -4: 3 f_c does too
}

TEST(PerzynaVonMises, ForwardsElasticAndReturnIsIdentity) {
  const PerzynaVonMises m = slope_perzyna();
  EXPECT_EQ(m.shear_modulus(), m.elastic.shear_modulus());
  EXPECT_EQ(m.bulk_modulus(), m.elastic.bulk_modulus());
  EXPECT_NEAR(m.sound_speed(2000), 200, 1e-12);
  const SymTensor outside = pure_shear(2e5, 3);
  expect_tensor_near(m.return_to_yield_surface(outside, 0, 0), outside, 0);
}

TEST(PerzynaVonMises, ValidateNamesTheParameter) {
  EXPECT_NO_THROW(slope_perzyna().validate());
  PerzynaVonMises m = slope_perzyna();
  m.yield_stress = 0;
  expect_invalid(m, {"yield_stress", "got 0"});
  m = slope_perzyna();
  m.fluidity = -1;
  expect_invalid(m, {"fluidity"});
  m = slope_perzyna();
  m.rate_exponent = 0;
  expect_invalid(m, {"rate_exponent"});
  m = slope_perzyna();
  m.strength_reduction_rate = -0.1;
  expect_invalid(m, {"strength_reduction_rate"});
  m = slope_perzyna();
  m.elastic.young_modulus = -1;
  expect_invalid(m, {"young_modulus"});
}

}  // namespace

// ---- the same models evaluated inside a parallel_for ------------------------------------------------
namespace {

constexpr int kIn = 14;   // strain rate (6), stress (6), plastic strain, time
constexpr int kOut = 13;  // stress rate (6), returned stress (6), plastic strain rate

using HostTable = Kokkos::View<Real**, Kokkos::LayoutRight, Kokkos::HostSpace>;

KOKKOS_INLINE_FUNCTION SymTensor row_tensor(Real a0, Real a1, Real a2, Real a3, Real a4, Real a5) {
  SymTensor t;
  t.xx = a0, t.yy = a1, t.zz = a2, t.xy = a3, t.yz = a4, t.xz = a5;
  return t;
}

/// Evaluates stress_rate and return_to_yield_surface of `model` for each input row inside a
/// parallel_for on the default execution space; returns the outputs on the host.
template <class Model>
HostTable evaluate_on_device(const Model& model, const HostTable& inputs) {
  using Space = Kokkos::DefaultExecutionSpace;
  const int n = static_cast<int>(inputs.extent(0));
  Kokkos::View<Real**, Kokkos::LayoutRight, Space::memory_space> in("material_inputs", n, kIn);
  Kokkos::View<Real**, Kokkos::LayoutRight, Space::memory_space> out("material_outputs", n, kOut);
  Kokkos::deep_copy(in, inputs);
  Kokkos::parallel_for(
      "evaluate_material", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(const int k) {
        const SymTensor eps = row_tensor(in(k, 0), in(k, 1), in(k, 2), in(k, 3), in(k, 4), in(k, 5));
        const SymTensor sigma = row_tensor(in(k, 6), in(k, 7), in(k, 8), in(k, 9), in(k, 10), in(k, 11));
        Real plastic_rate = 0;
        const SymTensor r = model.stress_rate(eps, sigma, in(k, 12), in(k, 13), plastic_rate);
        const SymTensor back = model.return_to_yield_surface(sigma, in(k, 12), in(k, 13));
        const Real values[kOut] = {r.xx,    r.yy,    r.zz,    r.xy,    r.yz,    r.xz,        back.xx,
                                   back.yy, back.zz, back.xy, back.yz, back.xz, plastic_rate};
        for (int c = 0; c < kOut; ++c) out(k, c) = values[c];
      });
  HostTable result("material_outputs_host", n, kOut);
  Kokkos::deep_copy(result, out);
  return result;
}

/// Random inputs: strain rates ~ strain_scale, stresses ~ stress_scale with mean shift, plus states
/// put on the Drucker-Prager surface of `dp` (so the plastic branches are exercised too).
HostTable random_inputs(int n, Real stress_scale, Real mean_shift, const DruckerPrager* dp) {
  HostTable t("material_inputs_host", n, kIn);
  spsph::test::Random rng(29);
  for (int k = 0; k < n; ++k) {
    const SymTensor eps = 1e-3 * random_tensor(rng);
    SymTensor sigma = stress_scale * random_tensor(rng);
    sigma.xx += mean_shift, sigma.yy += mean_shift, sigma.zz += mean_shift;
    if (dp != nullptr && k % 3 == 0) sigma = stress_on_surface(*dp, mean_shift * rng.uniform(), sigma);
    const Real values[kIn] = {eps.xx,
                              eps.yy,
                              eps.zz,
                              eps.xy,
                              eps.yz,
                              eps.xz,
                              sigma.xx,
                              sigma.yy,
                              sigma.zz,
                              sigma.xy,
                              sigma.yz,
                              sigma.xz,
                              0.02 * rng.uniform(),
                              5 * rng.uniform()};
    for (int c = 0; c < kIn; ++c) t(k, c) = values[c];
  }
  return t;
}

template <class Model>
void expect_device_matches_host(const Model& model, const HostTable& inputs, Real stress_rate_scale,
                                Real stress_scale) {
  const HostTable device = evaluate_on_device(model, inputs);
  int plastic = 0;
  for (int k = 0; k < static_cast<int>(inputs.extent(0)); ++k) {
    const SymTensor eps =
        row_tensor(inputs(k, 0), inputs(k, 1), inputs(k, 2), inputs(k, 3), inputs(k, 4), inputs(k, 5));
    const SymTensor sigma =
        row_tensor(inputs(k, 6), inputs(k, 7), inputs(k, 8), inputs(k, 9), inputs(k, 10), inputs(k, 11));
    Real plastic_rate = 0;
    const SymTensor r = model.stress_rate(eps, sigma, inputs(k, 12), inputs(k, 13), plastic_rate);
    const SymTensor back = model.return_to_yield_surface(sigma, inputs(k, 12), inputs(k, 13));
    const Real host[kOut] = {r.xx,    r.yy,    r.zz,    r.xy,    r.yz,    r.xz,        back.xx,
                             back.yy, back.zz, back.xy, back.yz, back.xz, plastic_rate};
    for (int c = 0; c < 12; ++c) {
      const Real scale = (c < 6 ? stress_rate_scale : stress_scale) + std::abs(host[c]);
      EXPECT_NEAR(device(k, c), host[c], 1e-12 * scale) << k << ", " << c;
    }
    EXPECT_NEAR(device(k, 12), host[12], 1e-12 * (1 + std::abs(host[12]))) << k;
    if (plastic_rate > 0) ++plastic;
  }
  EXPECT_GT(plastic + (std::is_same<Model, LinearElastic>::value ? 1 : 0), 0) << "no plastic state exercised";
}

TEST(MaterialsOnDevice, LinearElasticMatchesHost) {
  expect_device_matches_host(slope_elastic(), random_inputs(32, 1e5, 0, nullptr), 8e7 * 1e-3, 1e5);
}

TEST(MaterialsOnDevice, DruckerPragerMatchesHost) {
  const DruckerPrager dp = bui_soil(5000, 5);
  expect_device_matches_host(dp, random_inputs(48, 2e4, -1e4, &dp), 1.8e6 * 1e-3, 3e4);
}

TEST(MaterialsOnDevice, PerzynaVonMisesMatchesHost) {
  PerzynaVonMises m = slope_perzyna();
  m.softening_modulus = -8e6;
  m.strength_reduction_rate = 0.1;
  m.rate_exponent = 1.5;
  expect_device_matches_host(m, random_inputs(32, 3e5, -1e5, nullptr), 8e7 * 1e-3, 3e5);
}

}  // namespace

namespace {

TEST(DruckerPragerPrepare, MemoisedConstantsEqualTheDirectOnesAndNeverGoStale) {
  DruckerPrager dp = bui_soil(5000, 10);
  const auto direct = dp.cone();
  SymTensor stress{-4e4, -1e4, -2e4, 1.5e4, 0, 0};
  // Scale the deviator onto the cone (f = 0) so that the plastic branch runs.
  {
    const auto c = dp.cone();
    const SymTensor s = stress.deviator();
    const Real sqrt_j2 = std::sqrt(0.5 * s.contract(s)), i1 = stress.trace();
    const Real target = c.k_c - c.alpha_phi * i1;
    const Real f = target / sqrt_j2;
    const Real p = i1 / 3;
    stress = SymTensor{p + f * s.xx, p + f * s.yy, p + f * s.zz, f * s.xy, f * s.yz, f * s.xz};
  }
  const SymTensor d = stress.deviator();  // a shear strain rate along the deviator: loading
  const SymTensor rate{1e-9 * d.xx, 1e-9 * d.yy, 1e-9 * d.zz, 1e-9 * d.xy, 0, 0};
  Real p_direct = 0, p_prepared = 0;
  const SymTensor r_direct = dp.stress_rate(rate, stress, 0, 0, p_direct);
  dp.prepare();
  EXPECT_EQ(dp.cone().alpha_phi, direct.alpha_phi);  // bitwise: the same tan, once
  EXPECT_EQ(dp.cone().k_c, direct.k_c);
  const SymTensor r_prepared = dp.stress_rate(rate, stress, 0, 0, p_prepared);
  EXPECT_EQ(r_prepared.xx, r_direct.xx);
  EXPECT_EQ(r_prepared.yy, r_direct.yy);
  EXPECT_EQ(r_prepared.xy, r_direct.xy);
  EXPECT_GT(p_direct, 0) << "the test stress must be on the cone and loading";
  EXPECT_EQ(p_prepared, p_direct);
  dp.friction_angle = 30 * kPi / 180;  // changed after prepare(): evaluated afresh
  dp.dilatancy_angle = 5 * kPi / 180;
  EXPECT_EQ(dp.tan_phi(), std::tan(30 * kPi / 180));
  EXPECT_EQ(dp.sin_psi(), std::sin(5 * kPi / 180));
  const Real root30 = std::sqrt(9 + 12 * std::tan(30 * kPi / 180) * std::tan(30 * kPi / 180));
  EXPECT_EQ(dp.cone().alpha_phi, std::tan(30 * kPi / 180) / root30);  // the cone follows the angle
  dp.cohesion *= 2;                                                   // and the cohesion
  EXPECT_EQ(dp.cone().k_c, 3 * dp.cohesion / root30);
}

}  // namespace
