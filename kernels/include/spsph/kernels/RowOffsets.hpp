#pragma once
// Row offsets of a compressed sparse row structure (a cell grid's cells, a neighbour list's rows, a
// transposed list's rows) from its row counts. The counting pass stores row r's count one slot to
// the right, in offsets(r + 1), with offsets(0) = 0; the inclusive scan of those shifted counts is
// then the exclusive offsets: offsets(r) = the entries of rows 0 .. r-1, offsets(n) = all of them.

#include <spsph/core/Types.hpp>

#include <cstddef>

namespace spsph {

/// Turns offsets(1..num_rows), row r's count in offsets(r + 1), into the rows' exclusive offsets
/// (offsets(0) must be 0) and returns the number of entries. `label` names the kernel for the
/// profiling hooks (spsph run --timers).
template <class ExecSpace, class MemorySpace>
int shifted_counts_to_offsets(const ExecSpace& exec, const char* label, const IndexField<MemorySpace>& offsets,
                              std::size_t num_rows) {
  int total = 0;
  Kokkos::parallel_scan(
      label, Kokkos::RangePolicy<ExecSpace>(exec, 1, num_rows + 1),
      KOKKOS_LAMBDA(const std::size_t r, int& running, const bool final) {
        running += offsets(r);
        if (final) offsets(r) = running;
      },
      total);
  return total;
}

}  // namespace spsph
