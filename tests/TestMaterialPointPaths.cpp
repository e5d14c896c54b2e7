// Material points driven through the solver's own RK4 stages along prescribed strain paths,
// against an independent reference (tests/reference/material_point_paths.py: numpy, full 3x3
// tensors, Heun sub-steps 100 times smaller than the solver's step, written from the thesis's
// equations; its output is tests/data/material_point_paths.csv).
//
// Every node's velocity is held at u = L (x - x_c) and the positions are fixed, so with the CSPM
// gradient correction (Standard SPH) or MLS velocities and the CSPM-corrected gradient
// (Stress-Particle SPH) every stress carrier sees the velocity gradient L exactly and is one
// material point. The paths: a rigid rotation of a pre-stressed body (the stress must rotate with
// it, sigma(t) = R sigma_0 R^T: the sign of the Jaumann term, which the printed Eq. (3.53) gets
// wrong and no fast test caught), plane-strain biaxial compression and simple shear of a
// Drucker-Prager soil, with and without dilatancy, through the yield onset into plastic flow.
//
// Mutants (applied by hand, 2026-12-21): the printed Jaumann sign fails 5 of these tests (63 % of
// the stress scale off after the 1 rad rotation; 0.4-0.75 % in simple shear). Skipping the stress
// return on RK4 stages 1-3 (the audit's other survivor) changes no result here by more than
// 1.5e-8 of the scale: the rate of Eqs. (3.35)-(3.36) depends on the deviator only through
// s / sqrt(J2), which the radial scale-back leaves unchanged, so a returned and an unreturned stage
// state give the same rate except through the Jaumann term, by the stage's second-order drift off
// the cone times the spin. The mutant is equivalent to within that: no strain-path test at a usable
// step can kill it, and none is claimed to.

#include "TestCommon.hpp"

#include <spsph/core/Lattice.hpp>
#include <spsph/core/SmoothingKernel.hpp>
#include <spsph/core/StressLayout.hpp>
#include <spsph/core/StressPointLayout.hpp>
#include <spsph/core/materials/DruckerPrager.hpp>
#include <spsph/core/materials/LinearElastic.hpp>
#include <spsph/solver/PhaseSimulation.hpp>
#include <spsph/solver/StandardSphPhase.hpp>
#include <spsph/solver/StressParticlePhase.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace {

using spsph::Real;
using Exec = spsph::DefaultExecSpace;
using MS = Exec::memory_space;
using Kernel = spsph::CubicSplineKernel<2>;
using L2 = spsph::StressLayout<2>;

struct ReferenceRow {
  int step;
  Real sxx, syy, sxy, szz, eps_p;
};

struct Path {
  std::string name;
  Real young_modulus, poisson_ratio, cohesion, friction_deg, dilatancy_deg;
  Real L[2][2];
  Real s0[4];  // xx, yy, xy, zz
  Real dt;
  int steps;
  std::vector<ReferenceRow> rows;
  bool elastic() const { return cohesion == 0 && friction_deg == 0; }
  /// Largest stress component of the reference: the scale of the stress errors.
  Real stress_scale() const {
    Real m = 0;
    for (const auto& r : rows) m = std::max({m, std::abs(r.sxx), std::abs(r.syy), std::abs(r.sxy), std::abs(r.szz)});
    return m;
  }
  /// The reference's largest change over one solver step (averaged over each sample interval):
  /// of the stress, relative to stress_scale(), and of the plastic strain.
  std::pair<Real, Real> step_change() const {
    Real ds = 0, de = 0;
    for (std::size_t k = 1; k < rows.size(); ++k) {
      const auto &a = rows[k - 1], &b = rows[k];
      const Real n = b.step - a.step;
      ds = std::max({ds, std::abs(b.sxx - a.sxx) / n, std::abs(b.syy - a.syy) / n, std::abs(b.sxy - a.sxy) / n,
                     std::abs(b.szz - a.szz) / n});
      de = std::max(de, std::abs(b.eps_p - a.eps_p) / n);
    }
    return {ds / stress_scale(), de};
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string field; std::getline(ss, field, ',');) out.push_back(field);
  return out;
}

const std::map<std::string, Path>& reference_paths() {
  static const std::map<std::string, Path> paths = [] {
    std::map<std::string, Path> out;
    std::ifstream in(std::string(SPSPH_TEST_DATA_DIR) + "/material_point_paths.csv");
    for (std::string line; std::getline(in, line);) {
      if (line.empty() || line[0] == '#') continue;
      const auto f = split(line);
      if (f[0] == "path" && f.size() == 17) {
        Path p;
        p.name = f[1];
        p.young_modulus = std::stod(f[2]), p.poisson_ratio = std::stod(f[3]), p.cohesion = std::stod(f[4]);
        p.friction_deg = std::stod(f[5]), p.dilatancy_deg = std::stod(f[6]);
        p.L[0][0] = std::stod(f[7]), p.L[0][1] = std::stod(f[8]), p.L[1][0] = std::stod(f[9]);
        p.L[1][1] = std::stod(f[10]);
        for (int c = 0; c < 4; ++c) p.s0[c] = std::stod(f[11 + c]);
        p.dt = std::stod(f[15]), p.steps = std::stoi(f[16]);
        out[p.name] = p;
      } else if (f[0] == "ref" && f.size() == 8) {
        out.at(f[1]).rows.push_back(
            {std::stoi(f[2]), std::stod(f[3]), std::stod(f[4]), std::stod(f[5]), std::stod(f[6]), std::stod(f[7])});
      }
    }
    return out;
  }();
  return paths;
}

const Path& path(const std::string& name) {
  const auto& paths = reference_paths();
  const auto it = paths.find(name);
  if (it == paths.end()) throw std::runtime_error("material_point_paths.csv has no path " + name);
  return it->second;
}

constexpr Real dx = 0.1;

spsph::LatticeBlock<2> block() {
  spsph::LatticeBlock<2> b;
  b.origin = {0.0, 0.0};
  b.count = {5, 5};
  b.spacing = dx;
  b.density = 2000;
  b.placement = spsph::LatticePlacement::NodeCentred;
  return b;
}

/// The lattice with every velocity held at u = L (x - x_c), x_c the block's centre.
spsph::NodeSet<2, MS> driven_nodes(const Path& p, spsph::NodeConstraints<2, MS>& constraints) {
  auto nodes = spsph::make_lattice_nodes<2, MS>(block());
  const std::size_t n = nodes.size();
  constraints = spsph::NodeConstraints<2, MS>(n);
  constraints.any = true;
  auto x = spsph::test::to_host(nodes.position);
  auto u = Kokkos::create_mirror_view(nodes.velocity);
  auto mask = Kokkos::create_mirror_view(constraints.fixed_velocity_mask);
  const Real centre = 2 * dx;
  for (std::size_t i = 0; i < n; ++i) {
    const Real rel[2] = {x(i, 0) - centre, x(i, 1) - centre};
    for (int a = 0; a < 2; ++a) u(i, a) = p.L[a][0] * rel[0] + p.L[a][1] * rel[1];
    mask(i) = 0b11;
  }
  Kokkos::deep_copy(nodes.velocity, u);
  Kokkos::deep_copy(constraints.fixed_velocity, u);
  Kokkos::deep_copy(constraints.fixed_velocity_mask, mask);
  return nodes;
}

/// The path's settings with dt = p.dt / refine.
template <class Settings>
Settings driven_settings(const Path& p, int refine) {
  Settings s;
  s.dt = p.dt / refine;
  s.smoothing_length = 1.2 * dx;
  s.update_positions = false;  // material points: the gradient, not the motion, is prescribed
  return s;
}

spsph::LinearElastic elastic(const Path& p) {
  spsph::LinearElastic e;
  e.young_modulus = p.young_modulus;
  e.poisson_ratio = p.poisson_ratio;
  return e;
}

spsph::DruckerPrager soil(const Path& p) {
  spsph::DruckerPrager dp;
  dp.elastic = elastic(p);
  dp.cohesion = p.cohesion;
  dp.friction_angle = p.friction_deg * spsph::math::pi / 180;
  dp.dilatancy_angle = p.dilatancy_deg * spsph::math::pi / 180;
  dp.prepare();
  return dp;
}

template <class StressView>
void set_stress(const StressView& stress, const Path& p) {
  auto h = Kokkos::create_mirror_view(stress);
  for (std::size_t i = 0; i < h.extent(0); ++i) {
    h(i, L2::xx) = p.s0[0], h(i, L2::yy) = p.s0[1], h(i, L2::xy) = p.s0[2], h(i, L2::zz) = p.s0[3];
  }
  Kokkos::deep_copy(stress, h);
}

struct PathError {
  Real stress = 0;       // largest |sigma - sigma_ref| over carriers, components and samples, / scale
  Real plastic = 0;      // largest |eps_p - eps_p,ref|
  Real final_eps_p = 0;  // the solver's at the end (carrier 0)
  std::size_t carriers = 0;
};

/// Runs the path on `phase` (its stress carriers: `stress` and `plastic_strain` accessors) and
/// compares every carrier with the reference at every reference sample.
template <class Phase, class StressOf, class PlasticOf>
PathError run_path(const Path& p, Phase phase, StressOf stress_of, PlasticOf plastic_of, int refine) {
  set_stress(stress_of(phase), p);
  spsph::PhaseSimulation<2, Exec, std::tuple<Phase>> sim(p.dt / refine, std::move(phase));
  PathError err;
  const Real scale = p.stress_scale();
  std::size_t row = 0;
  for (int step = 0; step <= p.steps; ++step) {
    if (row < p.rows.size() && p.rows[row].step == step) {
      const auto s = spsph::test::to_host(stress_of(sim.template phase<0>()));
      const auto e = spsph::test::to_host(plastic_of(sim.template phase<0>()));
      const auto& r = p.rows[row];
      err.carriers = s.extent(0);
      for (std::size_t i = 0; i < s.extent(0); ++i) {
        const Real d = std::max({std::abs(s(i, L2::xx) - r.sxx), std::abs(s(i, L2::yy) - r.syy),
                                 std::abs(s(i, L2::xy) - r.sxy), std::abs(s(i, L2::zz) - r.szz)});
        err.stress = std::max(err.stress, d / scale);
        err.plastic = std::max(err.plastic, std::abs(e(i) - r.eps_p));
      }
      err.final_eps_p = e(0);
      ++row;
    }
    if (step < p.steps)
      for (int k = 0; k < refine; ++k) sim.step();
  }
  EXPECT_EQ(row, p.rows.size()) << p.name << ": reference samples not all reached";
  std::printf("%s, dt / %d, %zu carriers: stress error %.3e of %.4g Pa, plastic strain error %.3e of %.4g\n",
              p.name.c_str(), refine, err.carriers, err.stress, scale, err.plastic, p.rows.back().eps_p);
  return err;
}

template <class Material>
PathError run_standard(const Path& p, const Material& material, int refine = 1) {
  spsph::NodeConstraints<2, MS> constraints;
  auto nodes = driven_nodes(p, constraints);
  auto settings = driven_settings<spsph::StandardSphSettings<2>>(p, refine);
  settings.cspm = true;  // exact gradients of a linear velocity field at every node
  using Phase = spsph::StandardSphPhase<2, Material, Kernel, Exec>;
  return run_path(
      p, Phase(nodes, material, Kernel(settings.smoothing_length), settings, constraints),
      [](const Phase& ph) { return ph.stress(); }, [](const Phase& ph) { return ph.plastic_strain(); }, refine);
}

template <class Material>
PathError run_stress_particle(const Path& p, const Material& material, int refine = 1) {
  spsph::NodeConstraints<2, MS> constraints;
  auto nodes = driven_nodes(p, constraints);
  auto settings = driven_settings<spsph::StressParticleSettings<2>>(p, refine);
  settings.interpolation = spsph::InterpolationMethod::Mls;  // exact for a linear velocity field
  settings.cspm_velocity_gradient = true;
  using Phase = spsph::StressParticlePhase<2, Material, Kernel, Exec>;
  auto points = spsph::make_inside_stress_points<2, MS>(block(), spsph::InsideConfiguration::SP2);
  return run_path(
      p, Phase(nodes, points, material, Kernel(settings.smoothing_length), settings, constraints),
      [](const Phase& ph) { return ph.stress_points().stress; },
      [](const Phase& ph) { return ph.stress_points().plastic_strain; }, refine);
}

// Tolerances. A smooth path (the rotations: no switch of the rate law) is integrated to RK4
// accuracy, measured 1.3e-9 of the stress scale for (omega dt) = 0.005 over 200 steps, asserted
// 1e-8. Where a path reaches the yield surface, the rate switches from elastic to plastic inside
// a step, and that step's error is of first order: below the jump of the rate times part of the
// step. The bound asserted is half of the reference's largest change over one solver step (of
// the stress, and of the plastic strain), halved again with every halving of dt.
// Measured at dt = 1e-4 s: stress 4e-13 (biaxial, psi = 0) to 7.0e-4 (biaxial, psi = 10 deg) of
// the scale, plastic strain 0.02-0.2 % of its final value.
constexpr Real smooth_tolerance = 1e-8;

void expect_within_onset_bound(const Path& p, const PathError& e, int refine) {
  const auto [stress_step, plastic_step] = p.step_change();
  EXPECT_LT(e.stress, 0.5 * stress_step / refine) << p.name << ", dt / " << refine;
  EXPECT_LT(e.plastic, 0.5 * plastic_step / refine) << p.name << ", dt / " << refine;
  EXPECT_GT(e.final_eps_p, 1e-3) << p.name << ": the path must reach plastic flow to test it";
}

TEST(MaterialPointPaths, RigidRotationRotatesThePrestressStandardSph) {
  const Path& p = path("rotation_elastic");
  // The reference's last row is the analytic R sigma_0 R^T for 1 rad (numpy run: 3.7e-9 apart).
  const Real t = 1.0, c = std::cos(t), s = std::sin(t);
  const Real a = p.s0[0], b = p.s0[1], x = p.s0[2];
  const auto& last = p.rows.back();
  EXPECT_NEAR(last.sxx, c * c * a - 2 * c * s * x + s * s * b, 1e-6 * p.stress_scale());
  EXPECT_NEAR(last.syy, s * s * a + 2 * c * s * x + c * c * b, 1e-6 * p.stress_scale());
  EXPECT_NEAR(last.sxy, c * s * (a - b) + (c * c - s * s) * x, 1e-6 * p.stress_scale());
  const PathError e = run_standard(p, elastic(p));
  EXPECT_EQ(e.carriers, 25u);
  EXPECT_LT(e.stress, smooth_tolerance) << "the stress must rotate with the body (Jaumann rate, Eq. (3.56))";
}

TEST(MaterialPointPaths, RigidRotationRotatesThePrestressStressParticleSph) {
  const Path& p = path("rotation_elastic");
  const PathError e = run_stress_particle(p, elastic(p));
  EXPECT_EQ(e.carriers, 32u);  // SP2: two stress-points per lattice cell
  EXPECT_LT(e.stress, smooth_tolerance);
}

TEST(MaterialPointPaths, RotationOnTheYieldConeMakesNoPlasticFlow) {
  const Path& p = path("rotation_drucker_prager");
  for (const PathError& e : {run_standard(p, soil(p)), run_stress_particle(p, soil(p))}) {
    EXPECT_LT(e.stress, smooth_tolerance);
    EXPECT_EQ(e.final_eps_p, 0.0);
  }
}

class PlasticPaths : public ::testing::TestWithParam<const char*> {};

TEST_P(PlasticPaths, StandardSphFollowsTheReference) {
  const Path& p = path(GetParam());
  expect_within_onset_bound(p, run_standard(p, soil(p)), 1);
}

TEST_P(PlasticPaths, StressParticleSphFollowsTheReference) {
  const Path& p = path(GetParam());
  expect_within_onset_bound(p, run_stress_particle(p, soil(p)), 1);
}

TEST_P(PlasticPaths, ConvergesToTheReferenceAsTheStepShrinks) {
  // Halving dt three times: within the (halved) bound each time, and the plastic strain error at
  // dt / 8 at most half of that at dt (measured 2.7-10x smaller). Not monotone in between: where
  // the yield onset falls inside a step moves with dt.
  const Path& p = path(GetParam());
  PathError first, last;
  for (int m : {1, 2, 4, 8}) {
    const PathError e = run_standard(p, soil(p), m);
    expect_within_onset_bound(p, e, m);
    (m == 1 ? first : last) = e;
  }
  EXPECT_LT(last.plastic, 0.5 * first.plastic) << p.name;
}

INSTANTIATE_TEST_SUITE_P(DruckerPrager, PlasticPaths,
                         ::testing::Values("biaxial_psi0", "biaxial_psi10", "simple_shear_psi0", "simple_shear_psi10"));

}  // namespace
