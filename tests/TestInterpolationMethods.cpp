// Node <-> stress-point interpolation methods of Section 4.8: Average (Eqs. (4.123)-(4.124)),
// Shepard / SPH-CSPM (Eqs. (4.125)-(4.126)) and linear MLS (Eqs. (4.127)-(4.137)), in both
// directions (nodes -> stress-points, stress-points -> nodes) on lattices with the thesis's
// stress-point layouts: each equals an independent O(N^2) host evaluation; MLS reproduces linear
// fields at every target, boundaries and corners included; Shepard and Average reproduce constants;
// Average misses linear fields at off-centre SP2 points; degenerate MLS neighbourhoods fall back to
// the Shepard value; the dispatcher runs the method it is given.

#include "TestCommon.hpp"
#include "reference/DirectInterpolation.hpp"

#include <spsph/core/Lattice.hpp>
#include <spsph/core/SmoothingKernel.hpp>
#include <spsph/core/StressPointLayout.hpp>
#include <spsph/kernels/AverageInterpolation.hpp>
#include <spsph/kernels/MlsInterpolation.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/ShepardInterpolation.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace {

using spsph::InterpolationMethod;
using spsph::Real;

const InterpolationMethod all_methods[] = {InterpolationMethod::Average, InterpolationMethod::Shepard,
                                           InterpolationMethod::Mls};

template <class B>
class InterpolationMethodsTest : public ::testing::Test {
 protected:
  static constexpr int D = B::dim;
  using MS = typename B::memory_space;
  using Exec = typename B::exec_space;

  static constexpr Real dx = 0.1;
  static constexpr Real lo = -0.3;
  static int nodes_per_axis() { return D == 1 ? 16 : (D == 2 ? 10 : 8); }
  static Real hi() { return lo + (nodes_per_axis() - 1) * dx; }

  /// Positions with the mass and density the Shepard weights m / rho need.
  struct Particles {
    std::string name;
    spsph::VectorField<D, MS> position;
    spsph::ScalarField<MS> mass;
    spsph::ScalarField<MS> density;
    std::size_t size() const { return position.extent(0); }
  };

  struct Vec3 {
    Real v[3];
  };

  static spsph::LatticeBlock<D> block() {
    spsph::LatticeBlock<D> b;
    for (int d = 0; d < D; ++d) {
      b.count[d] = nodes_per_axis();
      b.origin[d] = lo;
    }
    b.spacing = dx;
    b.density = 1900;
    return b;
  }

  static Particles make_nodes() {
    const auto n = spsph::make_lattice_nodes<D, MS>(block());
    return {"nodes", n.position, n.mass, n.density};
  }

  static Particles from_stress_points(const std::string& name, const spsph::StressPointSet<D, MS>& sp) {
    return {name, sp.position, sp.mass, sp.density};
  }

  /// 3D has no thesis layout: the same patterns by hand, offsets in units of dx from every lattice
  /// cell's lower corner (inside) or from every node (outside), with the inside approach's masses.
  static Particles hand_made(const std::string& name, const std::vector<Vec3>& offsets, bool per_node) {
    const int m = per_node ? nodes_per_axis() : nodes_per_axis() - 1;
    std::size_t cells = 1;
    for (int d = 0; d < D; ++d) cells *= static_cast<std::size_t>(m);
    const std::size_t n = cells * offsets.size();
    spsph::VectorField<D, MS> x("hand_made.position", n);
    spsph::ScalarField<MS> mass("hand_made.mass", n), density("hand_made.density", n);
    auto xh = Kokkos::create_mirror_view(x);
    for (std::size_t q = 0; q < cells; ++q) {
      std::size_t rest = q;
      Real corner[3] = {};
      for (int d = 0; d < D; ++d) {
        corner[d] = static_cast<Real>(rest % static_cast<std::size_t>(m));
        rest /= static_cast<std::size_t>(m);
      }
      for (std::size_t k = 0; k < offsets.size(); ++k)
        for (int d = 0; d < D; ++d) xh(q * offsets.size() + k, d) = lo + (corner[d] + offsets[k].v[d]) * dx;
    }
    Kokkos::deep_copy(x, xh);
    Kokkos::deep_copy(mass, 1900 * dx * dx * dx / static_cast<Real>(offsets.size()));
    Kokkos::deep_copy(density, 1900.0);
    return {name, x, mass, density};
  }

  /// The stress-point sets every direction is checked with: the inside layouts SP1, SP2 (and SP3,
  /// SP4 in 2D) and the outside layouts IIB (and IA in 2D), r = dx / 3 (Section 4.8.4).
  static std::vector<Particles> stress_point_sets() {
    std::vector<Particles> sets;
    if constexpr (D == 3) {
      const Real t = 1.0 / 3.0, tt = 2.0 / 3.0;
      sets.push_back(hand_made("SP1", {Vec3{{0.5, 0.5, 0.5}}}, false));
      sets.push_back(hand_made("SP2", {Vec3{{t, t, t}}, Vec3{{tt, tt, tt}}}, false));
      sets.push_back(hand_made("IIB", {Vec3{{t, t, t}}, Vec3{{-t, -t, -t}}}, true));
    } else {
      const auto b = block();
      const auto n = spsph::make_lattice_nodes<D, MS>(b);
      using spsph::InsideConfiguration;
      using spsph::OutsideConfiguration;
      std::vector<InsideConfiguration> inside = {InsideConfiguration::SP1, InsideConfiguration::SP2};
      std::vector<OutsideConfiguration> outside = {OutsideConfiguration::IIB};
      if constexpr (D == 2) {
        inside.push_back(InsideConfiguration::SP3);
        inside.push_back(InsideConfiguration::SP4);
        outside.push_back(OutsideConfiguration::IA);
      }
      for (const auto c : inside)
        sets.push_back(from_stress_points(spsph::to_string(c), spsph::make_inside_stress_points<D, MS>(b, c)));
      for (const auto c : outside)
        sets.push_back(from_stress_points(spsph::to_string(c), spsph::make_outside_stress_points<D, MS>(n, dx, c)));
    }
    return sets;
  }

  /// f(x) = a + sum_d g_d x_d per component (component c scales the gradient by c + 1).
  static Real linear(const Real* x, int c) {
    Real f = 3.0 - c;
    for (int d = 0; d < D; ++d) f += (c + 1) * (0.7 - 0.4 * d) * x[d];
    return f;
  }

  enum class Field { Constant, Linear, Random };

  static spsph::MultiField<MS> make_field(const Particles& p, Field kind, int ncomp, std::uint64_t seed) {
    spsph::MultiField<MS> f("f", p.size(), ncomp);
    auto fh = Kokkos::create_mirror_view(f);
    const auto xh = spsph::test::to_host(p.position);
    spsph::test::Random rng(seed);
    for (std::size_t i = 0; i < p.size(); ++i) {
      Real x[3] = {};
      for (int d = 0; d < D; ++d) x[d] = xh(i, d);
      for (int c = 0; c < ncomp; ++c)
        fh(i, c) = kind == Field::Constant ? 5.0 + c : (kind == Field::Linear ? linear(x, c) : 2 * rng.uniform() - 1);
    }
    Kokkos::deep_copy(f, fh);
    return f;
  }

  /// Runs `method` through the dispatcher (or the method's own function when direct), with a
  /// neighbour list built out to list_factor times the kernel's support radius.
  template <class Kernel>
  static auto run(InterpolationMethod method, const Particles& targets, const Particles& sources, const Kernel& kernel,
                  const spsph::MultiField<MS>& f, Real list_factor = 1, bool direct = false) {
    const auto list =
        spsph::find_neighbours(Exec(), targets.position, sources.position, list_factor * kernel.support_radius());
    spsph::MultiField<MS> out("out", targets.size(), f.extent(1));
    Kokkos::deep_copy(out, -123.0);
    if (!direct) {
      spsph::interpolate(Exec(), method, list, targets.position, sources.position, sources.mass, sources.density,
                         kernel, f, out);
    } else if (method == InterpolationMethod::Average) {
      spsph::average_interpolate(Exec(), list, targets.position, sources.position, sources.mass, sources.density,
                                 kernel, f, out);
    } else if (method == InterpolationMethod::Shepard) {
      spsph::shepard_interpolate(Exec(), list, targets.position, sources.position, sources.mass, sources.density,
                                 kernel, f, out);
    } else {
      spsph::mls_interpolate(Exec(), list, targets.position, sources.position, sources.mass, sources.density, kernel, f,
                             out);
    }
    Kokkos::fence();
    return spsph::test::to_host(out);
  }

  /// O(N^2) host evaluation of `method` at every target, from the formulas alone: every source is
  /// visited, W > 0 decides membership. MLS solves the unscaled normal equations with Eigen's
  /// dynamic full-pivoting LU; *fallbacks counts the targets where it is not invertible.
  template <class Kernel>
  static Kokkos::View<Real**, Kokkos::LayoutLeft, Kokkos::HostSpace> oracle(
      InterpolationMethod method, const Particles& targets, const Particles& sources, const Kernel& kernel,
      const spsph::MultiField<MS>& f, int* fallbacks, Real* min_det_ratio = nullptr) {
    const auto xt = spsph::test::to_host(targets.position);
    const auto xs = spsph::test::to_host(sources.position);
    const auto m = spsph::test::to_host(sources.mass);
    const auto rho = spsph::test::to_host(sources.density);
    const auto fh = spsph::test::to_host(f);
    const int ncomp = static_cast<int>(f.extent(1));
    Kokkos::View<Real**, Kokkos::LayoutLeft, Kokkos::HostSpace> out("oracle", targets.size(), ncomp);
    *fallbacks = 0;
    for (std::size_t i = 0; i < targets.size(); ++i) {
      Eigen::MatrixXd a = Eigen::MatrixXd::Zero(D + 1, D + 1);
      Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(D + 1, ncomp);
      Eigen::VectorXd sum = Eigen::VectorXd::Zero(ncomp), weighted = Eigen::VectorXd::Zero(ncomp);
      Real count = 0, volume_weight = 0;
      for (std::size_t j = 0; j < sources.size(); ++j) {
        Real r2 = 0;
        for (int d = 0; d < D; ++d) r2 += (xs(j, d) - xt(i, d)) * (xs(j, d) - xt(i, d));
        const Real w = kernel.value(std::sqrt(r2));
        if (!(w > 0)) continue;
        Eigen::VectorXd p(D + 1);
        p(0) = 1;
        for (int d = 0; d < D; ++d) p(d + 1) = xs(j, d) - xt(i, d);
        count += 1;
        volume_weight += m(j) / rho(j) * w;
        a += w * p * p.transpose();
        for (int c = 0; c < ncomp; ++c) {
          sum(c) += fh(j, c);
          weighted(c) += m(j) / rho(j) * w * fh(j, c);
          rhs.col(c) += w * fh(j, c) * p;
        }
      }
      Eigen::VectorXd value = Eigen::VectorXd::Zero(ncomp);
      if (method == InterpolationMethod::Average) {
        if (count > 0) value = sum / count;
      } else if (method == InterpolationMethod::Shepard) {
        if (volume_weight > 0) value = weighted / volume_weight;
      } else {
        const Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
        if (min_det_ratio && count > D) {  // |det| of the radius-scaled matrix over (sum w)^(D+1)
          const Real scale = std::pow(kernel.support_radius(), 2 * D) * std::pow(a(0, 0), D + 1);
          *min_det_ratio = std::min(*min_det_ratio, std::abs(a.determinant()) / scale);
        }
        if (count > D && lu.isInvertible()) {
          value = lu.solve(rhs).row(0).transpose();
        } else {
          ++*fallbacks;
          if (a(0, 0) > 0) value = rhs.row(0).transpose() / a(0, 0);
        }
      }
      for (int c = 0; c < ncomp; ++c) out(i, c) = value(c);
    }
    return out;
  }

  template <class HostView>
  static bool near_corner(const HostView& x, std::size_t i) {
    bool corner = true;
    for (int d = 0; d < D; ++d) corner = corner && (x(i, d) < lo + dx + 1e-12 || x(i, d) > hi() - dx - 1e-12);
    return corner;
  }
  template <class HostView>
  static bool interior(const HostView& x, std::size_t i, Real reach) {
    bool inside = true;
    for (int d = 0; d < D; ++d) inside = inside && x(i, d) - reach >= lo - 1e-12 && x(i, d) + reach <= hi() + 1e-12;
    return inside;
  }

  /// Largest |out - expected(x)| / max(1, |expected|) over the targets, also over corner targets.
  template <class Out>
  static void linear_errors(const Particles& targets, const Out& out, Field kind, Real* all, Real* corner) {
    const auto x = spsph::test::to_host(targets.position);
    *all = 0;
    *corner = 0;
    for (std::size_t i = 0; i < targets.size(); ++i) {
      Real xi[3] = {};
      for (int d = 0; d < D; ++d) xi[d] = x(i, d);
      for (int c = 0; c < static_cast<int>(out.extent(1)); ++c) {
        const Real expected = kind == Field::Constant ? 5.0 + c : linear(xi, c);
        const Real err = std::abs(out(i, c) - expected) / std::max(Real(1), std::abs(expected));
        EXPECT_TRUE(std::isfinite(out(i, c))) << targets.name << " target " << i;
        *all = std::max(*all, err);
        if (near_corner(x, i)) *corner = std::max(*corner, err);
      }
    }
  }
};
TYPED_TEST_SUITE(InterpolationMethodsTest, spsph::test::BackendsAndDims, spsph::test::BackendName);

TYPED_TEST(InterpolationMethodsTest, MatchesBruteForceOracles) {
  using T = TestFixture;
  const auto nodes = T::make_nodes();
  const spsph::CubicSplineKernel<T::D> kernel(1.2 * T::dx);
  Real worst = 0, min_det_ratio = 1;
  for (const auto& sp : T::stress_point_sets()) {
    for (const bool to_stress_points : {true, false}) {
      const auto& targets = to_stress_points ? sp : nodes;
      const auto& sources = to_stress_points ? nodes : sp;
      const auto f = T::make_field(sources, T::Field::Random, 3, 17 + sources.size());
      for (const auto method : all_methods) {
        int fallbacks = 0;
        const auto expected = T::oracle(method, targets, sources, kernel, f, &fallbacks, &min_det_ratio);
        EXPECT_EQ(fallbacks, 0);
        // The second list is built with a 30% skin: pairs beyond the support must not count.
        for (const Real list_factor : {Real(1), Real(1.3)}) {
          const auto got = T::run(method, targets, sources, kernel, f, list_factor);
          Real err = 0;
          for (std::size_t i = 0; i < targets.size(); ++i)
            for (int c = 0; c < 3; ++c)
              err = std::max(err, std::abs(got(i, c) - expected(i, c)) / std::max(Real(1), std::abs(expected(i, c))));
          EXPECT_LE(err, 1e-12) << spsph::to_string(method) << " " << sources.name << " -> " << targets.name
                                << " list factor " << list_factor;
          worst = std::max(worst, err);
        }
      }
    }
  }
  // The lattices stay far from mls_interpolate's singularity threshold, corners included.
  EXPECT_GT(min_det_ratio, 1e3 * spsph::mls_relative_det_tolerance);
  std::cout << "[ info     ] largest relative deviation from the oracles " << worst
            << "; smallest scaled MLS |det M| / (sum w)^(Dim+1) " << min_det_ratio << "\n";
}

TYPED_TEST(InterpolationMethodsTest, MlsReproducesLinearFieldsAtEveryTarget) {
  using T = TestFixture;
  const auto nodes = T::make_nodes();
  Real worst = 0, worst_corner = 0;
  for (const auto& sp : T::stress_point_sets()) {
    for (const bool to_stress_points : {true, false}) {
      const auto& targets = to_stress_points ? sp : nodes;
      const auto& sources = to_stress_points ? nodes : sp;
      const auto f = T::make_field(sources, T::Field::Linear, 4, 0);
      Real all = 0, corner = 0;
      const auto cubic =
          T::run(InterpolationMethod::Mls, targets, sources, spsph::CubicSplineKernel<T::D>(1.2 * T::dx), f);
      T::linear_errors(targets, cubic, T::Field::Linear, &all, &corner);
      EXPECT_LE(all, 1e-10) << sources.name << " -> " << targets.name << " (cubic spline)";
      worst = std::max(worst, all);
      worst_corner = std::max(worst_corner, corner);
      const auto wendland =
          T::run(InterpolationMethod::Mls, targets, sources, spsph::WendlandC2Kernel<T::D>(1.3 * T::dx), f);
      T::linear_errors(targets, wendland, T::Field::Linear, &all, &corner);
      EXPECT_LE(all, 1e-10) << sources.name << " -> " << targets.name << " (Wendland C2)";
      worst = std::max(worst, all);
      worst_corner = std::max(worst_corner, corner);
    }
  }
  std::cout << "[ info     ] MLS linear-field relative error: max " << worst << ", at corner targets " << worst_corner
            << "\n";
}

TYPED_TEST(InterpolationMethodsTest, ShepardAndAverageReproduceConstantsEverywhere) {
  using T = TestFixture;
  const auto nodes = T::make_nodes();
  const spsph::CubicSplineKernel<T::D> kernel(1.2 * T::dx);
  for (const auto& sp : T::stress_point_sets()) {
    for (const bool to_stress_points : {true, false}) {
      const auto& targets = to_stress_points ? sp : nodes;
      const auto& sources = to_stress_points ? nodes : sp;
      const auto f = T::make_field(sources, T::Field::Constant, 3, 0);
      for (const auto method : all_methods) {
        Real all = 0, corner = 0;
        T::linear_errors(targets, T::run(method, targets, sources, kernel, f), T::Field::Constant, &all, &corner);
        EXPECT_LE(all, 1e-12) << spsph::to_string(method) << " " << sources.name << " -> " << targets.name;
      }
    }
  }
}

TYPED_TEST(InterpolationMethodsTest, AverageMissesLinearFieldsAtOffCentreSp2Points) {
  using T = TestFixture;
  const auto nodes = T::make_nodes();
  // h = 1.3 dx: with h = 1.2 dx the 18 nodes inside the support of a 2D SP2 point happen to have
  // their centroid exactly at the point, which would hide the bias.
  const spsph::CubicSplineKernel<T::D> kernel(1.3 * T::dx);
  const auto f = T::make_field(nodes, T::Field::Linear, 2, 0);
  const auto sets = T::stress_point_sets();
  for (const auto& sp : sets) {
    if (sp.name != "SP1" && sp.name != "SP2") continue;
    const auto out = T::run(InterpolationMethod::Average, sp, nodes, kernel, f);
    const auto x = spsph::test::to_host(sp.position);
    Real interior_error = 0;
    int interior_count = 0;
    for (std::size_t i = 0; i < sp.size(); ++i) {
      if (!T::interior(x, i, kernel.support_radius())) continue;
      ++interior_count;
      Real xi[3] = {};
      for (int d = 0; d < T::D; ++d) xi[d] = x(i, d);
      for (int c = 0; c < 2; ++c) {
        EXPECT_TRUE(std::isfinite(out(i, c))) << sp.name << " point " << i;  // std::max would drop a NaN
        interior_error = std::max(interior_error, std::abs(out(i, c) - T::linear(xi, c)));
      }
    }
    ASSERT_GT(interior_count, 0) << sp.name;
    if (sp.name == "SP1") {
      // Quad centres see a neighbourhood symmetric about them: the plain mean is exact there.
      EXPECT_LE(interior_error, 1e-12);
    } else {
      // Off-centre points do not: the mean sits at the neighbours' centroid, not at the target.
      // Measured 0.0467 (1D), 0.0167 (2D), 0.0025 (3D).
      EXPECT_GT(interior_error, 1e-3);
      EXPECT_LT(interior_error, T::D == 1 ? 0.1 : T::D == 2 ? 0.04 : 0.006);
      std::cout << "[ info     ] Average linear-field error at interior SP2 points (D = " << T::D
                << "): " << interior_error << "\n";
    }
  }
}

TYPED_TEST(InterpolationMethodsTest, MlsFallsBackToShepardOnDegenerateNeighbourhoods) {
  using T = TestFixture;
  constexpr int Dim = T::D;
  using Space = typename T::MS;
  // Sources on one line along x (collinear for D >= 2); in 1D spaced wider than the support so every
  // target sees at most one source (fewer than Dim + 1).
  const int ns = 10;
  const Real spacing = Dim == 1 ? 0.5 : 0.1;
  typename T::Particles sources{"row", spsph::VectorField<Dim, Space>("row.position", ns),
                                spsph::ScalarField<Space>("row.mass", ns),
                                spsph::ScalarField<Space>("row.density", ns)};
  auto xs = Kokkos::create_mirror_view(sources.position);
  for (int k = 0; k < ns; ++k)
    for (int d = 0; d < Dim; ++d) xs(k, d) = d == 0 ? k * spacing : 0.0;
  Kokkos::deep_copy(sources.position, xs);
  Kokkos::deep_copy(sources.mass, 2.0);
  Kokkos::deep_copy(sources.density, 4.0);
  // Targets on the line, beside it, at its end and far away.
  const Real target_offsets[4][2] = {{0.33, 0.0}, {0.47, 0.04}, {-0.05, -0.06}, {100.0, 100.0}};
  typename T::Particles targets{"targets", spsph::VectorField<Dim, Space>("targets.position", 4), {}, {}};
  auto xt = Kokkos::create_mirror_view(targets.position);
  for (int i = 0; i < 4; ++i)
    for (int d = 0; d < Dim; ++d) xt(i, d) = target_offsets[i][d == 0 ? 0 : 1];
  Kokkos::deep_copy(targets.position, xt);

  const spsph::CubicSplineKernel<Dim> kernel(1.2 * 0.1);
  const auto f = T::make_field(sources, T::Field::Random, 2, 5);
  const auto mls = T::run(InterpolationMethod::Mls, targets, sources, kernel, f);
  const auto shepard = T::run(InterpolationMethod::Shepard, targets, sources, kernel, f);
  const auto fh = spsph::test::to_host(f);
  int fallbacks = 0;
  const auto expected = T::oracle(InterpolationMethod::Mls, targets, sources, kernel, f, &fallbacks);
  EXPECT_EQ(fallbacks, 4);  // every target is degenerate
  for (int i = 0; i < 4; ++i) {
    Real wsum = 0, wf[2] = {};
    int with_weight = 0;
    for (int k = 0; k < ns; ++k) {
      Real r2 = 0;
      for (int d = 0; d < Dim; ++d) r2 += (xt(i, d) - xs(k, d)) * (xt(i, d) - xs(k, d));
      const Real w = kernel.value(std::sqrt(r2));
      with_weight += w > 0;
      wsum += w;
      for (int c = 0; c < 2; ++c) wf[c] += w * fh(k, c);
    }
    if (i < 3) {
      EXPECT_GT(with_weight, 0) << "target " << i;
    }
    for (int c = 0; c < 2; ++c) {
      const Real value = wsum > 0 ? wf[c] / wsum : 0.0;
      ASSERT_TRUE(std::isfinite(mls(i, c))) << "target " << i;
      EXPECT_NEAR(mls(i, c), value, 1e-13) << "target " << i;
      EXPECT_NEAR(mls(i, c), expected(i, c), 1e-13) << "target " << i;
      EXPECT_NEAR(mls(i, c), shepard(i, c), 1e-13) << "target " << i;  // uniform m / rho
    }
  }
  EXPECT_EQ(mls(3, 0), 0.0);  // no neighbour at all
}

TYPED_TEST(InterpolationMethodsTest, DispatcherCallsTheChosenMethod) {
  using T = TestFixture;
  const auto nodes = T::make_nodes();
  const spsph::CubicSplineKernel<T::D> kernel(1.2 * T::dx);
  const auto sets = T::stress_point_sets();
  const auto& sp = sets[1];  // SP2: off-centre, where the three methods differ
  ASSERT_EQ(sp.name, "SP2");
  const auto f = T::make_field(nodes, T::Field::Random, 2, 99);
  std::vector<decltype(T::run(all_methods[0], sp, nodes, kernel, f))> results;
  for (const auto method : all_methods) {
    const auto dispatched = T::run(method, sp, nodes, kernel, f);
    const auto direct = T::run(method, sp, nodes, kernel, f, 1, true);
    for (std::size_t i = 0; i < sp.size(); ++i)
      for (int c = 0; c < 2; ++c) {
        ASSERT_TRUE(std::isfinite(dispatched(i, c))) << spsph::to_string(method) << " point " << i;  // see diff below
        ASSERT_EQ(dispatched(i, c), direct(i, c)) << spsph::to_string(method);
      }
    results.push_back(dispatched);
  }
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b) {
      Real diff = 0;
      for (std::size_t i = 0; i < sp.size(); ++i) diff = std::max(diff, std::abs(results[a](i, 0) - results[b](i, 0)));
      EXPECT_GT(diff, 1e-6) << spsph::to_string(all_methods[a]) << " vs " << spsph::to_string(all_methods[b]);
    }
}

TEST(InterpolationMethod, Names) {
  EXPECT_STREQ(spsph::to_string(InterpolationMethod::Average), "average");
  EXPECT_STREQ(spsph::to_string(InterpolationMethod::Shepard), "shepard");
  EXPECT_STREQ(spsph::to_string(InterpolationMethod::Mls), "mls");
}

TEST(InterpolationMethod, RejectsMismatchedFields) {
  using HS = Kokkos::HostSpace;
  spsph::VectorField<2, HS> x("x", 3), t("t", 2);
  spsph::ScalarField<HS> m("m", 3), rho("rho", 3);
  Kokkos::deep_copy(m, 1.0);
  Kokkos::deep_copy(rho, 1.0);
  spsph::MultiField<HS> f("f", 3, 2), wrong_rows("out", 3, 2), wrong_cols("out", 2, 1);
  const spsph::CubicSplineKernel<2> w(0.6);
  const auto list = spsph::find_neighbours(Kokkos::DefaultHostExecutionSpace(), t, x, w.support_radius());
  for (const auto method : all_methods) {
    EXPECT_THROW(spsph::interpolate(Kokkos::DefaultHostExecutionSpace(), method, list, t, x, m, rho, w, f, wrong_rows),
                 std::invalid_argument);
    EXPECT_THROW(spsph::interpolate(Kokkos::DefaultHostExecutionSpace(), method, list, t, x, m, rho, w, f, wrong_cols),
                 std::invalid_argument);
  }
}

}  // namespace
