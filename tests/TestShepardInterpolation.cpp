// Shepard-normalised SPH interpolation (Eqs. (4.125)-(4.126)): constants everywhere and linear
// fields in the interior of a lattice are reproduced to round-off; near the boundary a linear
// field is not (which shows the test can tell). The form with W cached per pair gives bitwise the
// values of the form that evaluates W.

#include "TestCommon.hpp"

#include <spsph/core/Lattice.hpp>
#include <spsph/core/SmoothingKernel.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/ShepardInterpolation.hpp>

#include <cmath>

namespace {

using spsph::Real;

template <class B>
class ShepardInterpolationTest : public ::testing::Test {
 protected:
  static constexpr int D = B::dim;
  using MS = typename B::memory_space;
  using Exec = typename B::exec_space;

  static constexpr Real dx = 0.1;
  static int nodes_per_axis() { return D == 3 ? 10 : 16; }

  spsph::NodeSet<D, MS> nodes() const {
    spsph::LatticeBlock<D> b;
    for (int d = 0; d < D; ++d) {
      b.count[d] = nodes_per_axis();
      b.origin[d] = -0.3;
    }
    b.spacing = dx;
    b.density = 1900;
    return spsph::make_lattice_nodes<D, MS>(b);
  }

  /// Targets: the nodes themselves plus the SP1 stress-points at the quad centres (Section 4.8.4).
  spsph::VectorField<D, MS> targets(const spsph::NodeSet<D, MS>& n) const {
    const int m = nodes_per_axis() - 1;
    std::size_t count = 1;
    for (int d = 0; d < D; ++d) count *= m;
    const auto xn = spsph::test::to_host(n.position);
    spsph::VectorField<D, MS> t("targets", n.size() + count);
    auto h = Kokkos::create_mirror_view(t);
    for (std::size_t i = 0; i < n.size(); ++i)
      for (int d = 0; d < D; ++d) h(i, d) = xn(i, d);
    for (std::size_t k = 0; k < count; ++k) {
      std::size_t rest = k;
      for (int d = 0; d < D; ++d) {
        h(n.size() + k, d) = -0.3 + (static_cast<Real>(rest % m) + 0.5) * dx;
        rest /= m;
      }
    }
    Kokkos::deep_copy(t, h);
    return t;
  }

  /// f(x) = a + sum_d g_d x_d per component (component c scales the gradient by c + 1).
  static Real linear(const Real* x, int c) {
    Real f = 3.0 - c;
    for (int d = 0; d < D; ++d) f += (c + 1) * (0.7 - 0.4 * d) * x[d];
    return f;
  }

  template <class Kernel>
  void check(const Kernel& kernel, bool linear_field, Real interior_tol, Real* boundary_error) const {
    const auto n = nodes();
    const auto t = targets(n);
    const int ncomp = 4;
    spsph::MultiField<MS> f("f", n.size(), ncomp), out("out", t.extent(0), ncomp);
    auto fh = Kokkos::create_mirror_view(f);
    const auto xn = spsph::test::to_host(n.position);
    for (std::size_t i = 0; i < n.size(); ++i) {
      Real x[3] = {};
      for (int d = 0; d < D; ++d) x[d] = xn(i, d);
      for (int c = 0; c < ncomp; ++c) fh(i, c) = linear_field ? linear(x, c) : 5.0 + c;
    }
    Kokkos::deep_copy(f, fh);
    const auto list = spsph::find_neighbours(Exec(), t, n.position, kernel.support_radius());
    spsph::shepard_interpolate(Exec(), list, t, n.position, n.mass, n.density, kernel, f, out);
    const auto oh = spsph::test::to_host(out);
    const auto th = spsph::test::to_host(t);
    {  // the form with W cached per pair (update_pair_kernel_values): bitwise the same values
      Kokkos::View<Real*, MS> w;
      spsph::update_pair_kernel_values(Exec(), list, t, n.position, kernel, w);
      spsph::MultiField<MS> cached("cached", t.extent(0), ncomp);
      Kokkos::deep_copy(cached, -1.0);
      spsph::shepard_interpolate(Exec(), list, w, n.mass, n.density, f, cached);
      const auto ch = spsph::test::to_host(cached);
      for (std::size_t i = 0; i < ch.extent(0); ++i)
        for (int c = 0; c < ncomp; ++c) ASSERT_EQ(ch(i, c), oh(i, c)) << "target " << i << " component " << c;
      Kokkos::View<Real*, MS> short_values("short", list.num_pairs() > 0 ? list.num_pairs() - 1 : 0);
      EXPECT_THROW(spsph::shepard_interpolate(Exec(), list, short_values, n.mass, n.density, f, cached),
                   std::invalid_argument);
    }
    const Real lo = -0.3, hi = -0.3 + (nodes_per_axis() - 1) * dx, reach = kernel.support_radius();
    *boundary_error = 0;
    int interior = 0;
    for (std::size_t i = 0; i < th.extent(0); ++i) {
      Real x[3] = {};
      bool inside = true;
      for (int d = 0; d < D; ++d) {
        x[d] = th(i, d);
        inside = inside && x[d] - reach >= lo - 1e-12 && x[d] + reach <= hi + 1e-12;
      }
      for (int c = 0; c < ncomp; ++c) {
        const Real expected = linear_field ? linear(x, c) : 5.0 + c;
        const Real err = std::abs(oh(i, c) - expected);
        if (inside || !linear_field) {
          EXPECT_LE(err, interior_tol) << "target " << i << " component " << c;
        } else {
          EXPECT_TRUE(std::isfinite(err)) << "target " << i << " component " << c;  // std::max drops a NaN
          *boundary_error = std::max(*boundary_error, err);
        }
      }
      interior += inside;
    }
    EXPECT_GT(interior, 0);
  }
};
TYPED_TEST_SUITE(ShepardInterpolationTest, spsph::test::BackendsAndDims, spsph::test::BackendName);

TYPED_TEST(ShepardInterpolationTest, ReproducesConstantsEverywhere) {
  Real unused = 0;
  this->check(spsph::CubicSplineKernel<TestFixture::D>(1.2 * TestFixture::dx), false, 1e-12, &unused);
  this->check(spsph::WendlandC2Kernel<TestFixture::D>(1.3 * TestFixture::dx), false, 1e-12, &unused);
}

TYPED_TEST(ShepardInterpolationTest, ReproducesLinearFieldsInTheInterior) {
  // Near the boundary the truncated support biases the estimate: not reproduced, but by a bias of
  // the order of the field's change over the support. Measured largest boundary error: cubic spline
  // (h = 1.2 dx) 0.128 / 0.175 / 0.186 in 1D / 2D / 3D, Wendland C2 (h = dx) 0.108 / 0.105 / 0.109.
  Real boundary_error = 0;
  this->check(spsph::CubicSplineKernel<TestFixture::D>(1.2 * TestFixture::dx), true, 1e-12, &boundary_error);
  EXPECT_GT(boundary_error, 1e-4);
  EXPECT_LT(boundary_error, 0.4);
  boundary_error = 0;  // check() resets it too; kept explicit so the second check stands on its own
  this->check(spsph::WendlandC2Kernel<TestFixture::D>(TestFixture::dx), true, 1e-12, &boundary_error);
  EXPECT_GT(boundary_error, 1e-4);
  EXPECT_LT(boundary_error, 0.25);
}

TEST(ShepardInterpolation, TargetWithoutNeighboursGetsZero) {
  spsph::NodeSet<2, Kokkos::HostSpace> n(3);
  for (int i = 0; i < 3; ++i) {
    n.position(i, 0) = i;
    n.position(i, 1) = 0;
    n.mass(i) = 1;
    n.density(i) = 1;
  }
  spsph::VectorField<2, Kokkos::HostSpace> t("t", 1);
  t(0, 0) = 100;
  t(0, 1) = 100;
  spsph::MultiField<Kokkos::HostSpace> f("f", 3, 1), out("out", 1, 1);
  Kokkos::deep_copy(f, 7.0);
  Kokkos::deep_copy(out, -1.0);
  const spsph::CubicSplineKernel<2> w(0.6);
  const auto list = spsph::find_neighbours(Kokkos::DefaultHostExecutionSpace(), t, n.position, w.support_radius());
  spsph::shepard_interpolate(Kokkos::DefaultHostExecutionSpace(), list, t, n.position, n.mass, n.density, w, f, out);
  EXPECT_EQ(out(0, 0), 0.0);
}

}  // namespace
