// Prints the concurrency and a hash of a neighbour build + pair loops on a jittered 2D lattice.
// ctest runs it with 1 and with 2 OpenMP threads (tests/compare_thread_counts.cmake) and requires
// identical hashes: results must not depend on the thread count.

#include "reference/UnfusedVelocityGradient.hpp"

#include <spsph/core/Lattice.hpp>
#include <spsph/core/SmoothingKernel.hpp>
#include <spsph/kernels/DensitySummation.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/ShepardInterpolation.hpp>
#include <spsph/kernels/VelocityGradient.hpp>

#include <Kokkos_Core.hpp>

#include <cstdint>
#include <cstdio>
#include <cstring>

namespace {

struct Fnv1a {
  std::uint64_t h = 1469598103934665603ull;
  void add(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t k = 0; k < n; ++k) h = (h ^ b[k]) * 1099511628211ull;
  }
  template <class HostView>
  void add_view(const HostView& v) {
    add(v.data(), v.span() * sizeof(typename HostView::value_type));
  }
};

}  // namespace

int main(int argc, char* argv[]) {
  Kokkos::ScopeGuard kokkos(argc, argv);
  using Exec = spsph::DefaultExecSpace;
  using MS = Exec::memory_space;
  constexpr int D = 2;
  const spsph::Real dx = 0.01;
  spsph::LatticeBlock<D> block;
  block.count = {200, 150};
  block.spacing = dx;
  block.density = 2000;
  auto nodes = spsph::make_lattice_nodes<D, MS>(block);
  spsph::jitter_positions(nodes.position, 0.3 * dx, 2024);
  spsph::jitter_positions(nodes.velocity, 1.0, 7);
  const spsph::CubicSplineKernel<D> w(1.2 * dx);
  Exec exec;
  const auto list = spsph::find_neighbours(exec, nodes.position, nodes.position, w.support_radius());
  spsph::ScalarField<MS> rho("rho", nodes.size());
  spsph::TensorField<D, MS> grad("grad", nodes.size());
  spsph::MultiField<MS> u_smooth("u_smooth", nodes.size(), D);
  spsph::compute_density_summation(exec, list, nodes.position, nodes.position, nodes.mass, w, rho);
  spsph::compute_velocity_gradient(exec, list, nodes.position, nodes.velocity, nodes.position, nodes.velocity,
                                   nodes.mass, nodes.density, w, grad);
  spsph::shepard_interpolate(exec, list, nodes.position, nodes.position, nodes.mass, nodes.density, w, nodes.velocity,
                             u_smooth);
  exec.fence();

  Fnv1a hash;
  hash.add_view(Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.offsets));
  hash.add_view(Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.neighbours));
  hash.add_view(Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), rho));
  hash.add_view(Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), grad));
  hash.add_view(Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), u_smooth));
  std::printf("concurrency %d\n", static_cast<int>(exec.concurrency()));
  std::printf("pairs %zu\n", list.num_pairs());
  std::printf("hash %016llx\n", static_cast<unsigned long long>(hash.h));
  return 0;
}
