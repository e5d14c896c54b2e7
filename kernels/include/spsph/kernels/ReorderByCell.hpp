#pragma once
// Reordering a particle set by cell, for memory locality in the pair loops: after it, particles
// that are neighbours in space are close in memory. Any data indexed by the old numbering (e.g.
// stress-point owners) must be remapped with the returned permutation.

#include <spsph/core/NodeSet.hpp>
#include <spsph/core/Types.hpp>
#include <spsph/kernels/CellGrid.hpp>

#include <cstddef>

namespace spsph {

/// out(k, ...) = in(permutation(k), ...): returns a new View of the same type.
template <class ExecSpace, class View, class PermutationView>
View gather_rows(const ExecSpace& exec, const View& in, const PermutationView& permutation) {
  const std::size_t n = permutation.extent(0);
  View out(Kokkos::view_alloc(in.label(), Kokkos::WithoutInitializing), n);
  if constexpr (static_cast<int>(View::rank) == 1) {
    Kokkos::parallel_for(
        "spsph::gather_rows", Kokkos::RangePolicy<ExecSpace>(exec, 0, n),
        KOKKOS_LAMBDA(const std::size_t k) { out(k) = in(permutation(k)); });
  } else {
    const int ncomp = static_cast<int>(in.extent(1));
    Kokkos::parallel_for(
        "spsph::gather_rows", Kokkos::RangePolicy<ExecSpace>(exec, 0, n), KOKKOS_LAMBDA(const std::size_t k) {
          for (int c = 0; c < ncomp; ++c) out(k, c) = in(permutation(k), c);
        });
  }
  return out;
}

/// Reorders `nodes` into the cell order of `grid` (which must have been built from
/// nodes.position). Returns the permutation: new index k holds the node that had index
/// permutation(k). The grid is stale afterwards and must be rebuilt.
template <class ExecSpace, int Dim, class MemorySpace>
IndexField<MemorySpace> reorder_by_cell(const ExecSpace& exec, NodeSet<Dim, MemorySpace>& nodes,
                                        const CellGrid<Dim, MemorySpace>& grid) {
  const auto permutation = grid.sorted;
  nodes.position = gather_rows(exec, nodes.position, permutation);
  nodes.velocity = gather_rows(exec, nodes.velocity, permutation);
  nodes.mass = gather_rows(exec, nodes.mass, permutation);
  nodes.density = gather_rows(exec, nodes.density, permutation);
  nodes.flags = gather_rows(exec, nodes.flags, permutation);
  nodes.group = gather_rows(exec, nodes.group, permutation);
  exec.fence();
  return permutation;
}

}  // namespace spsph
