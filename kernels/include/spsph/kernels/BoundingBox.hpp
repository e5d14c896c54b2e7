#pragma once
// Axis-aligned bounding box of a particle set, by parallel min/max reductions (exact, so the
// result is independent of the reduction order and the thread count).

#include <spsph/core/Types.hpp>

#include <limits>

namespace spsph {

template <int Dim>
struct BoundingBox {
  Vec<Dim> lower;
  Vec<Dim> upper;
  bool empty = true;
};

template <class ExecSpace, int Dim, class MemorySpace>
BoundingBox<Dim> compute_bounding_box(const ExecSpace& exec, const VectorField<Dim, MemorySpace>& x) {
  BoundingBox<Dim> box;
  const std::size_t n = x.extent(0);
  for (int d = 0; d < Dim; ++d) {
    box.lower[d] = 0;
    box.upper[d] = 0;
  }
  if (n == 0) return box;
  box.empty = false;
  for (int d = 0; d < Dim; ++d) {
    Real lo = std::numeric_limits<Real>::max();
    Real hi = std::numeric_limits<Real>::lowest();
    Kokkos::parallel_reduce(
        "spsph::bounding_box_min", Kokkos::RangePolicy<ExecSpace>(exec, 0, n),
        KOKKOS_LAMBDA(const std::size_t i, Real& m) {
          if (x(i, d) < m) m = x(i, d);
        },
        Kokkos::Min<Real>(lo));
    Kokkos::parallel_reduce(
        "spsph::bounding_box_max", Kokkos::RangePolicy<ExecSpace>(exec, 0, n),
        KOKKOS_LAMBDA(const std::size_t i, Real& m) {
          if (x(i, d) > m) m = x(i, d);
        },
        Kokkos::Max<Real>(hi));
    box.lower[d] = lo;
    box.upper[d] = hi;
  }
  return box;
}

}  // namespace spsph
