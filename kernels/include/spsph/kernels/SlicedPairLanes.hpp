#pragma once
// How a loop over simd::lanes targets at a time (core/LaneSimd.hpp) walks a SlicedPairCache
// (SlicedPairCache.hpp): pass p covers group p / (8 / W)'s lanes lane0 .. lane0 + W - 1 (W = 8 with
// AVX-512: a group per pass; W = 4 with AVX2: a group in two passes). Row r of a pass holds the r-th
// pair of each of its W targets: x_ij and grad W are one vector load each, the neighbours' indices
// W consecutive ints. A target with fewer pairs than the pass's rows is padded (neighbour 0, zeros),
// which the loops mask out with has_pair. Shared by StandardSphRatesLanes.hpp and
// StressParticleStageLanes.hpp.

#include <spsph/core/LaneSimd.hpp>

#if SPSPH_LANE_SIMD
#include <spsph/kernels/SlicedPairCache.hpp>

#include <cstring>

namespace spsph::detail {

template <int Dim, class MemorySpace>
struct SlicedPairLanes {
  using V = simd::Reals;
  using M = simd::Masks;
  static constexpr int L = SlicedPairCache<Dim, MemorySpace>::lanes;  // targets per group of the cache
  static constexpr int W = simd::lanes;                               // targets per pass
  static_assert(L % W == 0, "a group of the cache splits into whole passes");

  int targets = 0, groups = 0;
  IndexField<MemorySpace> group_offset, group_rows, count;
  const int* neighbour = nullptr;
  const Real* xij = nullptr;
  const Real* grad_w = nullptr;
  const Real* w_pair = nullptr;  // W_ij per kept pair, when the cache was filled with_values

  explicit SlicedPairLanes(const SlicedPairCache<Dim, MemorySpace>& cache)
      : targets(static_cast<int>(cache.targets)),
        groups(static_cast<int>(cache.num_groups())),
        group_offset(cache.group_offset),
        group_rows(cache.group_rows),
        count(cache.count),
        neighbour(cache.neighbour.data()),
        xij(cache.xij.data()),
        grad_w(cache.grad_w.data()),
        w_pair(cache.w_pair.data()) {}

  int passes() const { return groups * (L / W); }

  struct Pass {
    int lane0 = 0, first = 0;                               // the first lane in its group, and its target
    int first_row = 0, rows = 0;                            // the group's rows, and how many are in use
    int target[W];                                          // the lane's target, or the last one for lanes past the end
    M length;                                               // pairs kept per lane
    int lanes_in_use = 0;                                   // lanes 0 .. lanes_in_use - 1 have a target
    M has_pair(int r) const { return length > (M{} + r); }  // the lanes whose target has an r-th pair
  };

  Pass pass(int p) const {
    Pass s;
    const int g = p / (L / W);
    s.lane0 = p % (L / W) * W;
    s.first = g * L + s.lane0;
    s.first_row = group_offset(g);
    s.rows = group_rows(g);
    for (int l = 0; l < W; ++l) {
      s.target[l] = s.first + l < targets ? s.first + l : targets - 1;
      s.length[l] = count(s.first + l);
    }
    s.lanes_in_use = targets - s.first < W ? targets - s.first : W;
    return s;
  }

  /// Entry index (row * L + lane) of lane 0 of row r of the pass.
  int entry(const Pass& s, int r) const { return (s.first_row + r) * L + s.lane0; }
  /// x_ij and grad W of row r's lanes.
  void load_row(const Pass& s, int r, V (&x)[Dim], V (&dw)[Dim]) const {
    const int row = s.first_row + r;
    for (int d = 0; d < Dim; ++d) {
      std::memcpy(&dw[d], grad_w + (row * Dim + d) * L + s.lane0, sizeof(V));
      std::memcpy(&x[d], xij + (row * Dim + d) * L + s.lane0, sizeof(V));
    }
  }
  /// The neighbours of row r's lanes.
  void load_neighbours(const Pass& s, int r, int (&j)[W]) const {
    for (int l = 0; l < W; ++l) j[l] = neighbour[entry(s, r) + l];
  }
  /// W_ij of row r's lanes (the cache filled with_values).
  V load_values(const Pass& s, int r) const {
    V w;
    std::memcpy(&w, w_pair + entry(s, r), sizeof(V));
    return w;
  }
};

}  // namespace spsph::detail
#endif
