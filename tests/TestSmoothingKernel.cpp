// Smoothing kernels: normalisation by quadrature, shape, derivative consistency, gradient
// antisymmetry, in 1D/2D/3D, and the same values when evaluated on every backend.

#include "TestCommon.hpp"

#include <spsph/core/SmoothingKernel.hpp>

#include <cmath>

namespace {

using spsph::Real;

template <template <int> class K, int D>
struct KernelCase {
  using kernel = K<D>;
  static constexpr int dim = D;
};

template <class T>
class SmoothingKernelTest : public ::testing::Test {};

using KernelCases = ::testing::Types<KernelCase<spsph::CubicSplineKernel, 1>, KernelCase<spsph::CubicSplineKernel, 2>,
                                     KernelCase<spsph::CubicSplineKernel, 3>, KernelCase<spsph::WendlandC2Kernel, 1>,
                                     KernelCase<spsph::WendlandC2Kernel, 2>, KernelCase<spsph::WendlandC2Kernel, 3>>;
TYPED_TEST_SUITE(SmoothingKernelTest, KernelCases);

/// Composite Simpson rule of f over [0, b] with n (even) intervals; the breakpoints q = 1, 2 of the
/// kernels fall on interval ends, so the piecewise polynomials are integrated almost exactly.
template <class F>
double simpson(F f, double b, int n) {
  const double dx = b / n;
  double s = f(0.0) + f(b);
  for (int k = 1; k < n; ++k) s += (k % 2 ? 4.0 : 2.0) * f(k * dx);
  return s * dx / 3;
}

/// Integral of W over R^Dim as a radial integral.
template <class Kernel>
double integral_over_space(const Kernel& w, int dim) {
  const double R = w.support_radius();
  auto radial = [&](double r) {
    const double shell = dim == 1 ? 2.0 : (dim == 2 ? 2 * M_PI * r : 4 * M_PI * r * r);
    return shell * w.value(r);
  };
  return simpson(radial, R, 4000);
}

TYPED_TEST(SmoothingKernelTest, IntegratesToOne) {
  for (const Real h : {0.01, 0.8, 3.0}) {
    const typename TypeParam::kernel w(h);
    EXPECT_NEAR(integral_over_space(w, TypeParam::dim), 1.0, 1e-10) << "h = " << h;
  }
}

TYPED_TEST(SmoothingKernelTest, LatticeSumIsNearOne) {
  // Sum of W dx^Dim over a fine Cartesian lattice approximates the integral independently of the
  // radial formula (catches a wrong power of h in alpha_d).
  const Real h = 0.37;
  const typename TypeParam::kernel w(h);
  const Real dx = h / 10;
  const int n = 21;  // lattice points per side of the support: [-2h, 2h] in steps of dx
  double sum = 0;
  const int dim = TypeParam::dim;
  const int total =
      dim == 1 ? (2 * n - 1) : (dim == 2 ? (2 * n - 1) * (2 * n - 1) : (2 * n - 1) * (2 * n - 1) * (2 * n - 1));
  for (int k = 0; k < total; ++k) {
    int rest = k;
    double r2 = 0;
    for (int d = 0; d < dim; ++d) {
      const int i = rest % (2 * n - 1) - (n - 1);
      rest /= (2 * n - 1);
      r2 += (i * dx) * (i * dx);
    }
    sum += w.value(std::sqrt(r2)) * std::pow(dx, dim);
  }
  EXPECT_NEAR(sum, 1.0, 2e-3);
}

TYPED_TEST(SmoothingKernelTest, CompactSupportAndPositivity) {
  const Real h = 0.5;
  const typename TypeParam::kernel w(h);
  EXPECT_DOUBLE_EQ(w.support_radius(), 2 * h);
  EXPECT_EQ(w.value(2 * h), 0.0);
  EXPECT_EQ(w.value(2.5 * h), 0.0);
  EXPECT_EQ(w.derivative(2 * h), 0.0);
  EXPECT_EQ(w.derivative(0.0), 0.0);
  for (int k = 0; k < 200; ++k) {
    const Real r = 2 * h * k / 200.0;
    EXPECT_GT(w.value(r), 0.0) << "r = " << r;
    if (k > 0) {
      EXPECT_LT(w.derivative(r), 0.0) << "r = " << r;
      EXPECT_LT(w.value(r), w.value(r - 2 * h / 200.0)) << "monotone decreasing";
    }
  }
}

TYPED_TEST(SmoothingKernelTest, DerivativeMatchesFiniteDifferenceAndIsContinuous) {
  const Real h = 1.3;
  const typename TypeParam::kernel w(h);
  const Real eps = 1e-6 * h;
  for (int k = 1; k < 100; ++k) {
    const Real r = 2 * h * k / 100.0;
    const Real fd = (w.value(r + eps) - w.value(r - eps)) / (2 * eps);
    EXPECT_NEAR(w.derivative(r), fd, 1e-6 * w.alpha * w.inv_h) << "r = " << r;
  }
  // C1 at the breakpoint q = 1 and at the support edge.
  EXPECT_NEAR(w.value(h - 1e-12), w.value(h + 1e-12), 1e-10 * w.alpha);
  EXPECT_NEAR(w.derivative(h - 1e-12), w.derivative(h + 1e-12), 1e-10 * w.alpha * w.inv_h);
  EXPECT_NEAR(w.derivative(2 * h - 1e-12), 0.0, 1e-10 * w.alpha * w.inv_h);
}

TYPED_TEST(SmoothingKernelTest, GradientIsAntisymmetricAndRadial) {
  constexpr int D = TypeParam::dim;
  const typename TypeParam::kernel w(0.7);
  spsph::test::Random rng(42);
  for (int trial = 0; trial < 50; ++trial) {
    spsph::Vec<D> xij, xji;
    Real r2 = 0;
    for (int d = 0; d < D; ++d) {
      xij[d] = 2.8 * (rng.uniform() - 0.5);
      xji[d] = -xij[d];
      r2 += xij[d] * xij[d];
    }
    const Real r = std::sqrt(r2);
    const auto gij = w.gradient(xij, r);
    const auto gji = w.gradient(xji, r);
    for (int d = 0; d < D; ++d) {
      EXPECT_EQ(gij[d], -gji[d]);
      EXPECT_NEAR(gij[d], w.derivative(r) * xij[d] / r, 1e-14 * std::abs(w.alpha));
    }
  }
  spsph::Vec<D> zero{};
  const auto g0 = w.gradient(zero, 0.0);
  for (int d = 0; d < D; ++d) EXPECT_EQ(g0[d], 0.0);
}

TEST(CubicSplineKernel, MatchesEquation420In2D) {
  // Eq. (4.20) with alpha_d = 15 / (7 pi h^2): W(0) = 2/3 alpha_d, W(h) = 1/6 alpha_d.
  const Real h = 0.4;
  const spsph::CubicSplineKernel<2> w(h);
  const Real alpha = 15 / (7 * M_PI * h * h);
  EXPECT_NEAR(w.value(0), alpha * 2 / 3, 1e-14 * alpha);
  EXPECT_NEAR(w.value(h), alpha / 6, 1e-14 * alpha);
  EXPECT_NEAR(w.value(1.5 * h), alpha * 0.125 / 6, 1e-14 * alpha);
  EXPECT_NEAR(w.value(0.5 * h), alpha * (0.5 * 0.125 - 0.25 + 2.0 / 3), 1e-14 * alpha);
  EXPECT_DOUBLE_EQ(spsph::CubicSplineKernel<1>(h).alpha, 1 / h);
  EXPECT_DOUBLE_EQ(spsph::CubicSplineKernel<3>(h).alpha, 3 / (2 * M_PI * h * h * h));
}

TEST(KernelType, ParsesCaseFileNames) {
  EXPECT_EQ(spsph::parse_kernel_type("cubic_spline"), spsph::KernelType::CubicSpline);
  EXPECT_EQ(spsph::parse_kernel_type("wendland_c2"), spsph::KernelType::WendlandC2);
  EXPECT_STREQ(spsph::to_string(spsph::KernelType::WendlandC2), "wendland_c2");
  try {
    spsph::parse_kernel_type("gaussian");
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("gaussian"), std::string::npos);
  }
}

}  // namespace

// ---- the same kernel evaluated inside a parallel_for on each backend ---------------------------
namespace {

template <class ExecSpace, class Kernel>
Kokkos::View<Real**, Kokkos::LayoutLeft, Kokkos::HostSpace> evaluate_on_backend(const Kernel& w, int n) {
  using MS = typename ExecSpace::memory_space;
  Kokkos::View<Real**, Kokkos::LayoutLeft, MS> out("kernel_values", n, 2);
  const Real dr = w.support_radius() / n;
  Kokkos::parallel_for(
      "evaluate_kernel", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(const int k) {
        out(k, 0) = w.value(k * dr);
        out(k, 1) = w.derivative(k * dr);
      });
  return spsph::test::to_host(out);
}

template <class B>
class KernelOnBackendTest : public ::testing::Test {};
TYPED_TEST_SUITE(KernelOnBackendTest, spsph::test::BackendsAndDims, spsph::test::BackendName);

TYPED_TEST(KernelOnBackendTest, DeviceValuesEqualHostValues) {
  const spsph::CubicSplineKernel<TypeParam::dim> cubic(0.3);
  const spsph::WendlandC2Kernel<TypeParam::dim> wendland(0.3);
  const int n = 64;
  const auto c = evaluate_on_backend<typename TypeParam::exec_space>(cubic, n);
  const auto w = evaluate_on_backend<typename TypeParam::exec_space>(wendland, n);
  for (int k = 0; k < n; ++k) {
    const Real r = cubic.support_radius() / n * k;
    EXPECT_NEAR(c(k, 0), cubic.value(r), 1e-13 * cubic.alpha);
    EXPECT_NEAR(c(k, 1), cubic.derivative(r), 1e-13 * cubic.alpha * cubic.inv_h);
    EXPECT_NEAR(w(k, 0), wendland.value(r), 1e-13 * wendland.alpha);
    EXPECT_NEAR(w(k, 1), wendland.derivative(r), 1e-13 * wendland.alpha * wendland.inv_h);
  }
}

}  // namespace
