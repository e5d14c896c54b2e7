#pragma once
// Neighbour lists in compressed sparse row form, between two particle sets (node -> node,
// node -> stress-point, stress-point -> node, * -> dummy) or within one.
//
// For target particle i, its neighbours are neighbours(offsets(i)) .. neighbours(offsets(i+1) - 1):
// every particle j of the binned source set with |x_i - x_j| < radius, in the fixed order in which
// the cell grid visits them. Built by two gathers (count, then fill) around an exclusive scan, so
// the list is identical for any thread count.

#include <spsph/core/Types.hpp>
#include <spsph/kernels/CellGrid.hpp>
#include <spsph/kernels/RowOffsets.hpp>

#include <cstddef>
#include <stdexcept>
#include <string>

namespace spsph {

enum class SelfPairs {
  Include,  // keep j == i (SPH sums such as density summation include the particle itself)
  Exclude,  // drop j == i; only meaningful when targets and sources are the same set
};

template <class MemorySpace>
struct NeighbourList {
  using memory_space = MemorySpace;
  IndexField<MemorySpace> offsets;     // [num_targets + 1]
  IndexField<MemorySpace> neighbours;  // source indices; the first num_pairs() are in use
  Real radius = 0;
  std::size_t pairs = 0;

  std::size_t num_targets() const { return offsets.extent(0) == 0 ? 0 : offsets.extent(0) - 1; }
  std::size_t num_pairs() const { return pairs; }
  /// Pairs the storage can hold before update_neighbour_list must reallocate.
  std::size_t capacity() const { return neighbours.extent(0); }

  KOKKOS_INLINE_FUNCTION int begin(int i) const { return offsets(i); }
  KOKKOS_INLINE_FUNCTION int end(int i) const { return offsets(i + 1); }
  KOKKOS_INLINE_FUNCTION int count(int i) const { return offsets(i + 1) - offsets(i); }
  KOKKOS_INLINE_FUNCTION int neighbour(int k) const { return neighbours(k); }
};

/// Geometry of one pair: x_ij = x_i - x_j and r = |x_ij|.
template <int Dim>
struct PairGeometry {
  Vec<Dim> xij;
  Real r;
};

template <int Dim, class TargetView, class SourceView>
KOKKOS_INLINE_FUNCTION PairGeometry<Dim> pair_geometry(const TargetView& xi, int i, const SourceView& xj, int j) {
  PairGeometry<Dim> p;
  Real r2 = 0;
  for (int d = 0; d < Dim; ++d) {
    p.xij[d] = xi(i, d) - xj(j, d);
    r2 += p.xij[d] * p.xij[d];
  }
  p.r = math::sqrt(r2);
  return p;
}

/// Recomputes `list` for the current positions: neighbours within `radius` in the set binned in
/// `grid` of every particle in `targets`. Reuses the list's storage when it is large enough (a
/// solver calls this every step), growing it by 25% headroom otherwise.
template <class ExecSpace, int Dim, class MemorySpace>
void update_neighbour_list(const ExecSpace& exec, NeighbourList<MemorySpace>& list,
                           const VectorField<Dim, MemorySpace>& targets, const CellGrid<Dim, MemorySpace>& grid,
                           Real radius, SelfPairs self = SelfPairs::Include) {
  if (!(radius > 0))
    throw std::invalid_argument("build_neighbour_list: radius must be > 0 (got " + std::to_string(radius) + ")");
  if (radius > grid.cell_size)
    throw std::invalid_argument("build_neighbour_list: radius " + std::to_string(radius) +
                                " exceeds the grid's cell size " + std::to_string(grid.cell_size) +
                                "; build the grid with a search radius >= the query radius");
  const bool same_set = targets.data() == grid.positions.data() && targets.extent(0) == grid.positions.extent(0);
  if (self == SelfPairs::Exclude && !same_set)
    throw std::invalid_argument("build_neighbour_list: SelfPairs::Exclude needs targets to be the binned set");

  const std::size_t n = targets.extent(0);
  list.radius = radius;
  if (list.offsets.extent(0) != n + 1) list.offsets = IndexField<MemorySpace>("spsph::NeighbourList::offsets", n + 1);
  const auto offsets = list.offsets;
  const Real radius2 = radius * radius;
  const bool skip_self = self == SelfPairs::Exclude;

  Kokkos::parallel_for(
      "spsph::neighbour_count", Kokkos::RangePolicy<ExecSpace>(exec, 0, n), KOKKOS_LAMBDA(const std::size_t i) {
        Vec<Dim> xi;
        for (int d = 0; d < Dim; ++d) xi[d] = targets(i, d);
        int count = 0;
        grid.for_each_within(xi, radius2, [&](const int j, const Vec<Dim>&, const Real) {
          if (!(skip_self && j == static_cast<int>(i))) ++count;
        });
        if (i == 0) offsets(0) = 0;
        offsets(i + 1) = count;
      });
  const int total = shifted_counts_to_offsets(exec, "spsph::neighbour_offsets", offsets, n);
  list.pairs = static_cast<std::size_t>(total);
  if (list.capacity() < list.pairs) {
    const std::size_t grown = list.capacity() == 0 ? list.pairs : list.pairs + list.pairs / 4;
    list.neighbours = IndexField<MemorySpace>();  // release before allocating the larger one
    list.neighbours = IndexField<MemorySpace>(
        Kokkos::view_alloc("spsph::NeighbourList::neighbours", Kokkos::WithoutInitializing), grown);
  }
  const auto neighbours = list.neighbours;
  Kokkos::parallel_for(
      "spsph::neighbour_fill", Kokkos::RangePolicy<ExecSpace>(exec, 0, n), KOKKOS_LAMBDA(const std::size_t i) {
        Vec<Dim> xi;
        for (int d = 0; d < Dim; ++d) xi[d] = targets(i, d);
        int k = offsets(i);
        grid.for_each_within(xi, radius2, [&](const int j, const Vec<Dim>&, const Real) {
          if (!(skip_self && j == static_cast<int>(i))) neighbours(k++) = j;
        });
      });
  exec.fence();
}

/// Neighbours within `radius` in `sources` (binned in `grid`) of every particle in `targets`, in a
/// new list with exactly the storage it needs.
template <class ExecSpace, int Dim, class MemorySpace>
NeighbourList<MemorySpace> build_neighbour_list(const ExecSpace& exec, const VectorField<Dim, MemorySpace>& targets,
                                                const CellGrid<Dim, MemorySpace>& grid, Real radius,
                                                SelfPairs self = SelfPairs::Include) {
  NeighbourList<MemorySpace> list;
  update_neighbour_list(exec, list, targets, grid, radius, self);
  return list;
}

/// Largest distance any particle has moved from `reference` (e.g. its position when the neighbour
/// list was built): a list built with a skin s stays complete while this is below s / 2.
template <class ExecSpace, int Dim, class MemorySpace>
Real max_displacement(const ExecSpace& exec, const VectorField<Dim, MemorySpace>& position,
                      const VectorField<Dim, MemorySpace>& reference) {
  Real max_r2 = 0;
  Kokkos::parallel_reduce(
      "spsph::max_displacement", Kokkos::RangePolicy<ExecSpace>(exec, 0, position.extent(0)),
      KOKKOS_LAMBDA(const std::size_t i, Real& m) {
        Real r2 = 0;
        for (int d = 0; d < Dim; ++d) r2 += (position(i, d) - reference(i, d)) * (position(i, d) - reference(i, d));
        if (r2 > m) m = r2;
      },
      Kokkos::Max<Real>(max_r2));
  return math::sqrt(max_r2);
}

/// Convenience: bin `sources` and query `targets` in one call.
template <class ExecSpace, int Dim, class MemorySpace>
NeighbourList<MemorySpace> find_neighbours(const ExecSpace& exec, const VectorField<Dim, MemorySpace>& targets,
                                           const VectorField<Dim, MemorySpace>& sources, Real radius,
                                           SelfPairs self = SelfPairs::Include) {
  const auto grid = build_cell_grid(exec, sources, radius);
  return build_neighbour_list(exec, targets, grid, radius, self);
}

}  // namespace spsph
