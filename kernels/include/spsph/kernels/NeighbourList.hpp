#pragma once
// Neighbour lists in compressed sparse row form, between two particle sets (node -> node,
// node -> stress-point, stress-point -> node, * -> dummy) or within one.
//
// For target particle i, its neighbours are neighbours(offsets(i)) .. neighbours(offsets(i+1) - 1):
// every particle j of the binned source set with |x_i - x_j| < radius, in the fixed order in which
// the cell grid visits them. Built by two gathers (count, then fill) around an exclusive scan, so
// the list is identical for any thread count. On host threads it is one search into a buffer per
// block of targets instead (the count pass was half a rebuild's time: bench/README.md).

#include <spsph/core/Types.hpp>
#include <spsph/kernels/CellGrid.hpp>
#include <spsph/kernels/RowOffsets.hpp>
#include <spsph/kernels/TargetBlocks.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

namespace spsph {

/// How update_neighbour_list searches; both give the same list (TestNeighbourList checks it).
enum class NeighbourSearch {
  Automatic,     // Blocks on host threads, CountAndFill elsewhere
  Blocks,        // one search pass, a buffer per block of targets (host execution spaces only)
  CountAndFill,  // two passes: count each row, scan, fill (any execution space)
};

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

namespace detail {

/// Makes room for list.pairs neighbours, with 25% headroom when the storage must grow.
template <class MemorySpace>
void reserve_neighbour_storage(NeighbourList<MemorySpace>& list) {
  if (list.capacity() >= list.pairs) return;
  const std::size_t grown = list.capacity() == 0 ? list.pairs : list.pairs + list.pairs / 4;
  list.neighbours = IndexField<MemorySpace>();  // release before allocating the larger one
  list.neighbours = IndexField<MemorySpace>(
      Kokkos::view_alloc("spsph::NeighbourList::neighbours", Kokkos::WithoutInitializing), grown);
}

/// Any memory space: two gathers over the cell grid, the first counting each target's neighbours,
/// the second writing them at the scanned offsets.
template <class ExecSpace, int Dim, class MemorySpace>
void search_by_count_and_fill(const ExecSpace& exec, NeighbourList<MemorySpace>& list,
                              const VectorField<Dim, MemorySpace>& targets, const CellGrid<Dim, MemorySpace>& grid,
                              Real radius2, bool skip_self) {
  const std::size_t n = targets.extent(0);
  const auto offsets = list.offsets;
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
  list.pairs = static_cast<std::size_t>(shifted_counts_to_offsets(exec, "spsph::neighbour_offsets", offsets, n));
  reserve_neighbour_storage(list);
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
}

/// Host threads: one grid search. The targets are cut into contiguous blocks, one per thread (at
/// most 64; `block_count` > 0 sets the number, for tests); each block appends its rows, in target
/// order, to a buffer of its own, and after the scan of the row counts the buffers are copied into
/// place. The same list as search_by_count_and_fill (each row in the grid's visiting order), for
/// half the distance tests. A failed allocation in a block is rethrown here, after the loop.
template <class ExecSpace, int Dim, class MemorySpace>
void search_by_blocks(const ExecSpace& exec, NeighbourList<MemorySpace>& list,
                      const VectorField<Dim, MemorySpace>& targets, const CellGrid<Dim, MemorySpace>& grid,
                      Real radius2, bool skip_self, int block_count = 0) {
  const TargetBlocks split = target_blocks(exec, static_cast<std::int64_t>(targets.extent(0)), block_count);
  const int blocks = split.count;
  // Each buffer starts at its share of the previous build's pairs (+ 25 %), so that a solver's
  // rebuilds, whose pair count changes little, rarely regrow one.
  const std::size_t expected = (list.pairs + list.pairs / 4) / static_cast<std::size_t>(blocks) + 64;
  std::vector<std::vector<int>> found(static_cast<std::size_t>(blocks));
  std::vector<std::exception_ptr> failed(static_cast<std::size_t>(blocks));
  const auto offsets = list.offsets;
  Kokkos::parallel_for("spsph::neighbour_search_blocks", Kokkos::RangePolicy<ExecSpace>(exec, 0, blocks),
                       [&](const int b) {
                         try {  // an exception must not leave an OpenMP thread (std::terminate)
                           std::vector<int>& rows = found[static_cast<std::size_t>(b)];
                           rows.reserve(expected);
                           for (std::int64_t i = split.begin(b); i < split.end(b); ++i) {
                             Vec<Dim> xi;
                             for (int d = 0; d < Dim; ++d) xi[d] = targets(i, d);
                             const std::size_t row_start = rows.size();
                             grid.for_each_within(xi, radius2, [&](const int j, const Vec<Dim>&, const Real) {
                               if (!(skip_self && j == static_cast<int>(i))) rows.push_back(j);
                             });
                             offsets(i + 1) = static_cast<int>(rows.size() - row_start);
                           }
                         } catch (...) {
                           failed[static_cast<std::size_t>(b)] = std::current_exception();
                         }
                       });
  exec.fence();
  for (const auto& error : failed)
    if (error) std::rethrow_exception(error);
  offsets(0) = 0;
  list.pairs =
      static_cast<std::size_t>(shifted_counts_to_offsets(exec, "spsph::neighbour_offsets", offsets, targets.extent(0)));
  reserve_neighbour_storage(list);
  int* const neighbours = list.neighbours.data();
  Kokkos::parallel_for("spsph::neighbour_copy_blocks", Kokkos::RangePolicy<ExecSpace>(exec, 0, blocks),
                       [&](const int b) {
                         const std::vector<int>& rows = found[static_cast<std::size_t>(b)];
                         std::copy(rows.begin(), rows.end(), neighbours + offsets(split.begin(b)));
                       });
  exec.fence();  // before the buffers go out of scope
}

}  // namespace detail

/// Recomputes `list` for the current positions: neighbours within `radius` in the set binned in
/// `grid` of every particle in `targets`. Reuses the list's storage when it is large enough (a
/// solver calls this every step), growing it by 25% headroom otherwise. On host threads one search
/// pass (detail::search_by_blocks), elsewhere a count and a fill pass: the same list.
template <class ExecSpace, int Dim, class MemorySpace>
void update_neighbour_list(const ExecSpace& exec, NeighbourList<MemorySpace>& list,
                           const VectorField<Dim, MemorySpace>& targets, const CellGrid<Dim, MemorySpace>& grid,
                           Real radius, SelfPairs self = SelfPairs::Include,
                           NeighbourSearch search = NeighbourSearch::Automatic) {
  if (!(radius > 0))
    throw std::invalid_argument("build_neighbour_list: radius must be > 0 (got " + std::to_string(radius) + ")");
  if (radius > grid.cell_size)
    throw std::invalid_argument("build_neighbour_list: radius " + std::to_string(radius) +
                                " exceeds the grid's cell size " + std::to_string(grid.cell_size) +
                                "; build the grid with a search radius >= the query radius");
  const bool same_set = targets.data() == grid.positions.data() && targets.extent(0) == grid.positions.extent(0);
  if (self == SelfPairs::Exclude && !same_set)
    throw std::invalid_argument("build_neighbour_list: SelfPairs::Exclude needs targets to be the binned set");
  if (search == NeighbourSearch::Automatic)
    search = runs_on_host<ExecSpace>() ? NeighbourSearch::Blocks : NeighbourSearch::CountAndFill;
  if (search == NeighbourSearch::Blocks && !runs_on_host<ExecSpace>())
    throw std::invalid_argument("build_neighbour_list: the blocked search needs a host execution space");

  const std::size_t n = targets.extent(0);
  list.radius = radius;
  if (list.offsets.extent(0) != n + 1) list.offsets = IndexField<MemorySpace>("spsph::NeighbourList::offsets", n + 1);
  const Real radius2 = radius * radius;
  const bool skip_self = self == SelfPairs::Exclude;
  if constexpr (runs_on_host<ExecSpace>()) {
    if (search == NeighbourSearch::Blocks) {
      detail::search_by_blocks(exec, list, targets, grid, radius2, skip_self);  // fences
      return;
    }
  }
  detail::search_by_count_and_fill(exec, list, targets, grid, radius2, skip_self);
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
