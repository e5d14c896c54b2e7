// Semi-discrete dispersion of the 1D bar schemes of Section 5.2 (h = dx, cubic spline), built from
// spsph's own kernel gradients on an infinite periodic lattice (dx = 1, rho = E = 1, so c = 1 and the
// exact frequency of wavenumber k is omega = theta = k dx).
//
//   Standard SPH: du_i/dt = sum_j V (sigma_i + sigma_j) dW_ij/dx_i, dsigma_i/dt = sum_j V (u_j - u_i) dW_ij/dx_i
//   Stress-Particle SPH (Dyka 1995): two stress-points per node at +-dx/4, volume dx/2; a node's
//   stress is the mean of its pair, a stress-point's velocity its node's (Section 4.8).
//
// What it shows (and why the Dyka 1995 bar cannot meet a "plateaus within 5 %" criterion at 41
// nodes without AV, whichever method): at h = dx both schemes have the same phase error at
// moderate wavenumbers (omega / theta ~ 0.85 at theta = 1: the kernel's smoothing, not the
// staggering, sets it), so a square wave rings in both. The methods differ at the shortest waves:
// Standard SPH's omega -> 0 as theta -> pi (the zero-energy mode, which does not propagate), while
// the stress-points keep omega ~ 0.76, i.e. they see and propagate the odd-even mode.

#include <gtest/gtest.h>

#include <spsph/core/SmoothingKernel.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <complex>

namespace {

using C = std::complex<double>;
const spsph::CubicSplineKernel<1> kernel(1.0);  // h = dx = 1

/// dW(x_i - x_j)/dx_i for x_i - x_j = s.
double dw(double s) { return kernel.gradient(spsph::Vec<1>{s}, std::abs(s))[0]; }

/// Largest |omega| of Standard SPH at theta: u_n, sigma_n ~ exp(i theta n).
double standard_omega(double theta) {
  C a_us = 0, a_su = 0;  // du/dt = a_us sigma, dsigma/dt = a_su u
  for (int m = -3; m <= 3; ++m) {
    if (m == 0) continue;
    const C phase = std::exp(C(0, theta * m));
    a_us += dw(-m) * phase;          // x_n - x_{n+m} = -m; the sigma_i term sums to zero
    a_su += dw(-m) * (phase - 1.0);  // (u_{n+m} - u_n) dW/dx_n
  }
  return std::sqrt(std::abs(a_us * a_su));
}

/// Acoustic frequency of the Dyka scheme: unknowns (u_n, sigma+_n, sigma-_n), stress-points at
/// n + r and n - r, owner transfer.
double stress_particle_omega(double theta, double r = 0.25) {
  Eigen::Matrix3cd a = Eigen::Matrix3cd::Zero();
  for (int m = -4; m <= 4; ++m)
    for (int side = 0; side < 2; ++side) {
      const double s = m + (side == 0 ? r : -r);  // stress-point position relative to node n
      if (std::abs(s) >= 2) continue;
      a(0, 1 + side) += 0.5 * dw(-s) * std::exp(C(0, theta * m));  // V_sp = dx / 2
    }
  for (int side = 0; side < 2; ++side) {
    const double xj = side == 0 ? r : -r;
    for (int m = -4; m <= 4; ++m) {
      const double t = m - xj;  // node n+m relative to the stress-point
      if (std::abs(t) >= 2) continue;
      a(1 + side, 0) += dw(-t) * (std::exp(C(0, theta * m)) - 1.0);  // u_j = u_n (owner)
    }
  }
  Eigen::ComplexEigenSolver<Eigen::Matrix3cd> solver(a);
  double omega = 0;
  for (int k = 0; k < 3; ++k) omega = std::max(omega, std::abs(solver.eigenvalues()(k).imag()));
  for (int k = 0; k < 3; ++k) EXPECT_LT(std::abs(solver.eigenvalues()(k).real()), 1e-12);  // neutral: no growth
  return omega;
}

TEST(BarDispersion, BothSchemesAreConsistentForLongWaves) {
  EXPECT_NEAR(standard_omega(0.05) / 0.05, 1.0, 1e-3);
  EXPECT_NEAR(stress_particle_omega(0.05) / 0.05, 1.0, 1e-3);
}

TEST(BarDispersion, AtHEqualDxBothHaveTheSamePhaseErrorAtModerateWavenumbers) {
  // Measured: 0.841 (Standard), 0.846 (stress-points) at theta = 1.
  const double std1 = standard_omega(1.0), sp1 = stress_particle_omega(1.0);
  EXPECT_NEAR(std1, 0.84, 0.01);
  EXPECT_NEAR(sp1, std1, 0.01);
}

TEST(BarDispersion, OnlyTheStressPointsPropagateTheOddEvenMode) {
  // theta = 3 (close to pi): Standard 0.141, stress-points 0.758; at theta = pi Standard's is 0,
  // the stress-points' 0.750. Two-sided, so that a NaN or a wrong root cannot pass.
  EXPECT_LT(standard_omega(M_PI), 1e-12);
  EXPECT_LT(standard_omega(3.0), 0.2);
  EXPECT_GT(standard_omega(3.0), 0.1);
  EXPECT_NEAR(stress_particle_omega(3.0), 0.758, 0.01);
  EXPECT_NEAR(stress_particle_omega(M_PI), 0.750, 0.01);
}

}  // namespace
