// Pair loops over neighbour lists against O(N^2) brute force, their physical sense on a lattice,
// reordering by cell, and bitwise-identical results on every backend.

#include "BruteForce.hpp"
#include "TestCommon.hpp"
#include "reference/UnfusedVelocityGradient.hpp"

#include <spsph/core/Lattice.hpp>
#include <spsph/core/SmoothingKernel.hpp>
#include <spsph/kernels/DensitySummation.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/ReorderByCell.hpp>
#include <spsph/kernels/VelocityGradient.hpp>

#include <cmath>
#include <cstring>

namespace {

using spsph::Real;

template <int D, class MS>
spsph::NodeSet<D, MS> jittered_block(int n, Real dx, Real jitter) {
  spsph::LatticeBlock<D> b;
  for (int d = 0; d < D; ++d) b.count[d] = n;
  b.spacing = dx;
  b.density = 2000;
  auto nodes = spsph::make_lattice_nodes<D, MS>(b);
  spsph::jitter_positions(nodes.position, jitter * dx, 99);
  // A linear velocity field u = A x with A[a][b] = 0.1 (a + 1) - 0.05 b.
  auto x = spsph::test::to_host(nodes.position);
  auto u = Kokkos::create_mirror_view(nodes.velocity);
  for (std::size_t i = 0; i < nodes.size(); ++i)
    for (int a = 0; a < D; ++a) {
      u(i, a) = 0;
      for (int c = 0; c < D; ++c) u(i, a) += (0.1 * (a + 1) - 0.05 * c) * x(i, c);
    }
  Kokkos::deep_copy(nodes.velocity, u);
  return nodes;
}

template <class B>
class PairLoopTest : public ::testing::Test {
 protected:
  static constexpr int D = B::dim;
  using MS = typename B::memory_space;
  using Exec = typename B::exec_space;
  static int n() { return D == 3 ? 10 : (D == 2 ? 24 : 60); }
};
TYPED_TEST_SUITE(PairLoopTest, spsph::test::BackendsAndDims, spsph::test::BackendName);

TYPED_TEST(PairLoopTest, DensityAndVelocityGradientMatchBruteForce) {
  constexpr int Dim = TestFixture::D;
  using Mem = typename TestFixture::MS;
  const Real dx = 0.05;
  const auto nodes = jittered_block<Dim, Mem>(TestFixture::n(), dx, 0.2);
  const spsph::CubicSplineKernel<Dim> w(1.2 * dx);
  typename TestFixture::Exec exec;
  const auto list = spsph::find_neighbours(exec, nodes.position, nodes.position, w.support_radius());
  spsph::ScalarField<Mem> rho("rho", nodes.size());
  spsph::TensorField<Dim, Mem> grad("grad", nodes.size());
  spsph::compute_density_summation(exec, list, nodes.position, nodes.position, nodes.mass, w, rho);
  spsph::compute_velocity_gradient(exec, list, nodes.position, nodes.velocity, nodes.position, nodes.velocity,
                                   nodes.mass, nodes.density, w, grad);
  const auto x = spsph::test::to_host(nodes.position);
  const auto u = spsph::test::to_host(nodes.velocity);
  const auto m = spsph::test::to_host(nodes.mass);
  const auto rho0 = spsph::test::to_host(nodes.density);
  const auto rho_h = spsph::test::to_host(rho);
  const auto grad_h = spsph::test::to_host(grad);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    Real rho_ref = 0, grad_ref[3][3] = {};
    for (std::size_t j = 0; j < nodes.size(); ++j) {  // O(N^2) over all particles
      Real xij[3] = {}, r2 = 0;
      for (int d = 0; d < Dim; ++d) {
        xij[d] = x(i, d) - x(j, d);
        r2 += xij[d] * xij[d];
      }
      const Real r = std::sqrt(r2);
      rho_ref += m(j) * w.value(r);
      const Real dwdr = r > 0 ? w.derivative(r) / r : 0.0;
      for (int a = 0; a < Dim; ++a)
        for (int b = 0; b < Dim; ++b) grad_ref[a][b] += m(j) / rho0(j) * (u(j, a) - u(i, a)) * dwdr * xij[b];
    }
    EXPECT_NEAR(rho_h(i), rho_ref, 1e-12 * rho_ref) << "node " << i;
    for (int a = 0; a < Dim; ++a)
      for (int b = 0; b < Dim; ++b) EXPECT_NEAR(grad_h(i, a, b), grad_ref[a][b], 1e-12) << "node " << i;
  }
}

TYPED_TEST(PairLoopTest, LatticeInteriorRecoversDensityAndLinearVelocityGradient) {
  constexpr int Dim = TestFixture::D;
  using Mem = typename TestFixture::MS;
  const Real dx = 0.05;
  const auto nodes = jittered_block<Dim, Mem>(TestFixture::n(), dx, 0.0);
  const spsph::CubicSplineKernel<Dim> w(1.2 * dx);
  typename TestFixture::Exec exec;
  const auto list = spsph::find_neighbours(exec, nodes.position, nodes.position, w.support_radius());
  spsph::ScalarField<Mem> rho("rho", nodes.size());
  spsph::TensorField<Dim, Mem> grad("grad", nodes.size());
  spsph::compute_density_summation(exec, list, nodes.position, nodes.position, nodes.mass, w, rho);
  spsph::compute_velocity_gradient(exec, list, nodes.position, nodes.velocity, nodes.position, nodes.velocity,
                                   nodes.mass, nodes.density, w, grad);
  const auto x = spsph::test::to_host(nodes.position);
  const auto rho_h = spsph::test::to_host(rho);
  const auto grad_h = spsph::test::to_host(grad);
  const Real hi = (TestFixture::n() - 1) * dx, reach = w.support_radius();
  int interior = 0;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    bool inside = true;
    for (int d = 0; d < Dim; ++d) inside = inside && x(i, d) >= reach && x(i, d) <= hi - reach;
    if (!inside) continue;
    ++interior;
    EXPECT_NEAR(rho_h(i), 2000.0, 0.01 * 2000.0);
    for (int a = 0; a < Dim; ++a)
      for (int b = 0; b < Dim; ++b) EXPECT_NEAR(grad_h(i, a, b), 0.1 * (a + 1) - 0.05 * b, 0.02 * 0.3);
  }
  EXPECT_GT(interior, 0);
}

TYPED_TEST(PairLoopTest, ReorderingByCellPermutesResultsBitwise) {
  constexpr int Dim = TestFixture::D;
  using Mem = typename TestFixture::MS;
  const Real dx = 0.05;
  auto nodes = jittered_block<Dim, Mem>(TestFixture::n(), dx, 0.3);
  const spsph::CubicSplineKernel<Dim> w(1.2 * dx);
  typename TestFixture::Exec exec;
  auto density_of = [&](const spsph::NodeSet<Dim, Mem>& set) {
    const auto list = spsph::find_neighbours(exec, set.position, set.position, w.support_radius());
    spsph::ScalarField<Mem> rho("rho", set.size());
    spsph::compute_density_summation(exec, list, set.position, set.position, set.mass, w, rho);
    return spsph::test::to_host(rho);
  };
  const auto before = density_of(nodes);
  const auto old_mass = spsph::test::to_host(nodes.mass);
  const auto grid = spsph::build_cell_grid(exec, nodes.position, w.support_radius());
  const auto perm = spsph::test::to_host(spsph::reorder_by_cell(exec, nodes, grid));
  const auto after = density_of(nodes);
  const auto new_mass = spsph::test::to_host(nodes.mass);
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    EXPECT_EQ(new_mass(k), old_mass(perm(k)));
    EXPECT_EQ(after(k), before(perm(k))) << "same neighbours, same order, same sum";
  }
  // After reordering, the particles of each cell are contiguous and in cell order.
  const auto regrid = spsph::build_cell_grid(exec, nodes.position, w.support_radius());
  const auto sorted = spsph::test::to_host(regrid.sorted);
  for (std::size_t k = 0; k < nodes.size(); ++k) EXPECT_EQ(sorted(k), static_cast<int>(k));
}

// ---- bitwise identical results on every backend ------------------------------------------------

template <int Dim, class Exec>
std::vector<Real> pair_loop_fingerprint() {
  using Mem = typename Exec::memory_space;
  const Real dx = 0.05;
  const auto nodes = jittered_block<Dim, Mem>(Dim == 3 ? 12 : 40, dx, 0.25);
  const spsph::CubicSplineKernel<Dim> w(1.2 * dx);
  Exec exec;
  const auto list = spsph::find_neighbours(exec, nodes.position, nodes.position, w.support_radius());
  spsph::ScalarField<Mem> rho("rho", nodes.size());
  spsph::TensorField<Dim, Mem> grad("grad", nodes.size());
  spsph::compute_density_summation(exec, list, nodes.position, nodes.position, nodes.mass, w, rho);
  spsph::compute_velocity_gradient(exec, list, nodes.position, nodes.velocity, nodes.position, nodes.velocity,
                                   nodes.mass, nodes.density, w, grad);
  std::vector<Real> out;
  const auto rho_h = spsph::test::to_host(rho);
  const auto grad_h = spsph::test::to_host(grad);
  const auto nb = spsph::test::to_host(list.neighbours);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    out.push_back(rho_h(i));
    for (int a = 0; a < Dim; ++a)
      for (int b = 0; b < Dim; ++b) out.push_back(grad_h(i, a, b));
  }
  for (std::size_t k = 0; k < nb.extent(0); ++k) out.push_back(nb(k));  // neighbour order too
  return out;
}

template <int Dim>
void expect_backends_bitwise_equal() {
#if defined(KOKKOS_ENABLE_SERIAL) && defined(KOKKOS_ENABLE_OPENMP)
  // With one OpenMP thread the comparison would be Serial against Serial in disguise.
  if (Kokkos::OpenMP().concurrency() < 2)
    GTEST_SKIP() << "needs 2 or more OpenMP threads (OMP_NUM_THREADS), has " << Kokkos::OpenMP().concurrency();
  const auto serial = pair_loop_fingerprint<Dim, Kokkos::Serial>();
  const auto openmp = pair_loop_fingerprint<Dim, Kokkos::OpenMP>();
  ASSERT_EQ(serial.size(), openmp.size());
  EXPECT_EQ(std::memcmp(serial.data(), openmp.data(), serial.size() * sizeof(Real)), 0);
#else
  GTEST_SKIP() << "needs both the Serial and OpenMP backends";
#endif
}

TEST(PairLoopDeterminism, SerialAndOpenMPAreBitwiseIdentical1D) { expect_backends_bitwise_equal<1>(); }
TEST(PairLoopDeterminism, SerialAndOpenMPAreBitwiseIdentical2D) { expect_backends_bitwise_equal<2>(); }
TEST(PairLoopDeterminism, SerialAndOpenMPAreBitwiseIdentical3D) { expect_backends_bitwise_equal<3>(); }

}  // namespace
