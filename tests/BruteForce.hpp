#pragma once
// O(N^2) reference implementations the optimised kernels are checked against. Plain host loops,
// written for obviousness rather than speed, using the same pair-distance arithmetic.

#include <spsph/core/Types.hpp>

#include <algorithm>
#include <vector>

namespace spsph::test {

/// For each target i, the sorted list of sources j with |x_i - x_j|^2 < radius^2.
template <class HostTargets, class HostSources>
std::vector<std::vector<int>> brute_force_neighbours(const HostTargets& targets, const HostSources& sources, int dim,
                                                     Real radius, bool exclude_self) {
  const Real radius2 = radius * radius;
  std::vector<std::vector<int>> result(targets.extent(0));
  for (std::size_t i = 0; i < targets.extent(0); ++i) {
    for (std::size_t j = 0; j < sources.extent(0); ++j) {
      if (exclude_self && i == j) continue;
      Real r2 = 0;
      for (int d = 0; d < dim; ++d) {
        const Real dx = targets(i, d) - sources(j, d);
        r2 += dx * dx;
      }
      if (r2 < radius2) result[i].push_back(static_cast<int>(j));
    }
  }
  return result;
}

/// The neighbour list as sorted per-target vectors (its own order is by cell, not by index).
template <class List>
std::vector<std::vector<int>> sorted_neighbours(const List& list) {
  const auto offsets = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.offsets);
  const auto neighbours = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.neighbours);
  std::vector<std::vector<int>> result(list.num_targets());
  for (std::size_t i = 0; i < result.size(); ++i) {
    result[i].assign(neighbours.data() + offsets(i), neighbours.data() + offsets(i + 1));
    std::sort(result[i].begin(), result[i].end());
  }
  return result;
}

}  // namespace spsph::test
