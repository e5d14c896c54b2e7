#pragma once
// Uniform cell grid for neighbour binning, rebuilt from scratch on every call.
//
// Binning is a parallel counting sort: count particles per cell (atomic increments of integers),
// exclusive scan to cell offsets, fill, then sort each cell's slice by particle index. The last step
// makes the layout, and so every neighbour list and every sum built from it, identical for any
// thread count and backend (the fill order of atomics is not).
//
// The grid spans the bounding box of the particles at build time, so particles that have left the
// original domain are always covered. The cell edge is at least the search radius, so all
// neighbours of a point lie in the 3^Dim cells around it.

#include <spsph/core/Math.hpp>
#include <spsph/core/Types.hpp>
#include <spsph/kernels/BoundingBox.hpp>
#include <spsph/kernels/RowOffsets.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>

namespace spsph {

template <int Dim, class MemorySpace>
struct CellGrid {
  static constexpr int dim = Dim;
  using memory_space = MemorySpace;

  VectorField<Dim, MemorySpace> positions;  // the binned particle set
  Vec<Dim> origin{};
  Real cell_size = 1;
  Real inv_cell_size = 1;
  Kokkos::Array<int, Dim> cells{};        // cells per axis (>= 1)
  IndexField<MemorySpace> cell_offsets;   // [num_cells + 1]: slice of `sorted` per cell
  IndexField<MemorySpace> sorted;         // particle indices ordered by cell, ascending in a cell
  IndexField<MemorySpace> particle_cell;  // flat cell index of each particle

  std::size_t num_particles() const { return positions.extent(0); }
  int num_cells() const {
    int n = 1;
    for (int d = 0; d < Dim; ++d) n *= cells[d];
    return n;
  }

  /// Integer cell coordinate of x on axis d, clamped to [-2, cells[d] + 1] so that far-away query
  /// points cannot overflow; coordinates outside [0, cells[d]) hold no particles.
  KOKKOS_INLINE_FUNCTION int cell_coordinate(Real x, int d) const {
    const Real c = math::floor((x - origin[d]) * inv_cell_size);
    return static_cast<int>(math::clamp(c, Real(-2), Real(cells[d] + 1)));
  }

  KOKKOS_INLINE_FUNCTION int flat_index(const Kokkos::Array<int, Dim>& c) const {
    int flat = c[Dim - 1];
    for (int d = Dim - 2; d >= 0; --d) flat = flat * cells[d] + c[d];
    return flat;  // x fastest
  }

  /// Calls f(j, x_ij, r2) for every binned particle j with r2 = |x - x_j|^2 < radius2, where
  /// x_ij = x - x_j. Visits cells in a fixed order (x fastest) and particles by ascending index
  /// within a cell. Cells adjacent along x are adjacent in `sorted`, so each row of up to three
  /// cells is one contiguous slice.
  template <class F>
  KOKKOS_INLINE_FUNCTION void for_each_within(const Vec<Dim>& x, Real radius2, F&& f) const {
    Kokkos::Array<int, Dim> lo, hi, c;
    for (int d = 0; d < Dim; ++d) {
      const int cd = cell_coordinate(x[d], d);
      lo[d] = math::max(cd - 1, 0);
      hi[d] = math::min(cd + 1, cells[d] - 1);
      if (lo[d] > hi[d]) return;
      c[d] = lo[d];
    }
    while (true) {
      c[0] = lo[0];
      const int row_first = flat_index(c);
      const int end = cell_offsets(row_first + (hi[0] - lo[0]) + 1);
      for (int k = cell_offsets(row_first); k < end; ++k) {
        const int j = sorted(k);
        Vec<Dim> xij;
        Real r2 = 0;
        for (int d = 0; d < Dim; ++d) {
          xij[d] = x[d] - positions(j, d);
          r2 += xij[d] * xij[d];
        }
        if (r2 < radius2) f(j, xij, r2);
      }
      // Advance the odometer over the rows (axes 1 .. Dim-1).
      int d = 1;
      while (d < Dim && c[d] == hi[d]) {
        c[d] = lo[d];
        ++d;
      }
      if (d >= Dim) return;
      ++c[d];
    }
  }
};

namespace detail {

/// In-place ascending sort of v[begin, end): insertion sort for short slices, heapsort otherwise
/// (no recursion, no allocation: device friendly).
template <class View>
KOKKOS_INLINE_FUNCTION void sort_slice(const View& v, int begin, int end) {
  const int n = end - begin;
  if (n < 2) return;
  if (n <= 32) {
    for (int a = begin + 1; a < end; ++a) {
      const auto key = v(a);
      int b = a - 1;
      while (b >= begin && key < v(b)) {
        v(b + 1) = v(b);
        --b;
      }
      v(b + 1) = key;
    }
    return;
  }
  auto sift_down = [&](int root, int size) {
    while (true) {
      int child = 2 * root + 1;
      if (child >= size) return;
      if (child + 1 < size && v(begin + child) < v(begin + child + 1)) ++child;
      if (!(v(begin + root) < v(begin + child))) return;
      const auto t = v(begin + root);
      v(begin + root) = v(begin + child);
      v(begin + child) = t;
      root = child;
    }
  };
  for (int start = n / 2 - 1; start >= 0; --start) sift_down(start, n);
  for (int last = n - 1; last > 0; --last) {
    const auto t = v(begin);
    v(begin) = v(begin + last);
    v(begin + last) = t;
    sift_down(0, last);
  }
}

}  // namespace detail

/// Largest number of cells a grid may have, for n particles: a very spread-out set gets coarser
/// cells rather than an enormous, mostly empty grid.
inline double max_grid_cells(std::size_t n) { return 4096.0 + 8.0 * static_cast<double>(n); }

/// Bins the particles at x into cells of edge >= search_radius.
template <class ExecSpace, int Dim, class MemorySpace>
CellGrid<Dim, MemorySpace> build_cell_grid(const ExecSpace& exec, const VectorField<Dim, MemorySpace>& x,
                                           Real search_radius) {
  if (!(search_radius > 0))
    throw std::invalid_argument("build_cell_grid: search radius must be > 0 (got " + std::to_string(search_radius) +
                                ")");
  const std::size_t n = x.extent(0);
  if (n > static_cast<std::size_t>(std::numeric_limits<int>::max() / 2))
    throw std::length_error("build_cell_grid: too many particles for 32-bit indices");

  CellGrid<Dim, MemorySpace> grid;
  grid.positions = x;
  const BoundingBox<Dim> box = compute_bounding_box(exec, x);
  // NaN or inf positions (a diverged state) give no grid: the cell size search below would never end.
  for (int d = 0; d < Dim; ++d) {
    if (!std::isfinite(box.lower[d]) || !std::isfinite(box.upper[d]))
      throw std::domain_error("build_cell_grid: particle positions are not finite (the state has diverged)");
    // Finite positions whose span overflows (|x| near 1e308) would make the cell-size search
    // below divide inf by inf and never end.
    if (!std::isfinite(box.upper[d] - box.lower[d]))
      throw std::domain_error("build_cell_grid: the particles span more than 1e308 m (the state has diverged)");
  }
  // A hair above the radius: a point pair closer than the radius can then never be two cells apart
  // through rounding of (x - origin) / cell_size.
  Real cell = search_radius * (1 + 1e-8);
  while (true) {
    double total = 1;
    for (int d = 0; d < Dim; ++d) {
      const Real extent = box.upper[d] - box.lower[d];
      total *= math::floor(extent / cell) + 1;
    }
    if (total <= max_grid_cells(n)) break;
    cell *= 2;
  }
  grid.cell_size = cell;
  grid.inv_cell_size = 1 / cell;
  for (int d = 0; d < Dim; ++d) {
    grid.origin[d] = box.lower[d];
    grid.cells[d] = static_cast<int>(math::floor((box.upper[d] - box.lower[d]) * grid.inv_cell_size)) + 1;
  }
  const int ncells = grid.num_cells();

  grid.cell_offsets = IndexField<MemorySpace>("spsph::CellGrid::cell_offsets", ncells + 1);
  grid.sorted = IndexField<MemorySpace>(Kokkos::view_alloc("spsph::CellGrid::sorted", Kokkos::WithoutInitializing), n);
  grid.particle_cell =
      IndexField<MemorySpace>(Kokkos::view_alloc("spsph::CellGrid::particle_cell", Kokkos::WithoutInitializing), n);
  IndexField<MemorySpace> fill_cursor("spsph::CellGrid::fill_cursor", ncells);

  const auto g = grid;
  const auto offsets = grid.cell_offsets;
  const auto sorted = grid.sorted;
  const auto particle_cell = grid.particle_cell;

  // 1. Cell of each particle and per-cell counts (stored one slot to the right for the scan).
  Kokkos::parallel_for(
      "spsph::bin_count", Kokkos::RangePolicy<ExecSpace>(exec, 0, n), KOKKOS_LAMBDA(const std::size_t i) {
        Kokkos::Array<int, Dim> c;
        for (int d = 0; d < Dim; ++d) c[d] = math::clamp(g.cell_coordinate(x(i, d), d), 0, g.cells[d] - 1);
        const int flat = g.flat_index(c);
        particle_cell(i) = flat;
        Kokkos::atomic_fetch_add(&offsets(flat + 1), 1);
      });
  // 2. Inclusive scan of the shifted counts = exclusive offsets.
  shifted_counts_to_offsets(exec, "spsph::bin_offsets", offsets, ncells);
  // 3. Fill (order within a cell depends on scheduling here) ...
  Kokkos::parallel_for(
      "spsph::bin_fill", Kokkos::RangePolicy<ExecSpace>(exec, 0, n), KOKKOS_LAMBDA(const std::size_t i) {
        const int c = particle_cell(i);
        sorted(offsets(c) + Kokkos::atomic_fetch_add(&fill_cursor(c), 1)) = static_cast<int>(i);
      });
  // 4. ... so sort each cell's slice: the result is unique.
  Kokkos::parallel_for(
      "spsph::bin_sort_cells", Kokkos::RangePolicy<ExecSpace>(exec, 0, ncells),
      KOKKOS_LAMBDA(const int c) { detail::sort_slice(sorted, offsets(c), offsets(c + 1)); });
  exec.fence();
  return grid;
}

}  // namespace spsph
