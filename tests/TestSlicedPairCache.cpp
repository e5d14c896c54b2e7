// The sliced pair cache (kernels/SlicedPairCache.hpp) against the list it is filled from: for every
// target, its entries are exactly the list entries with grad W != 0, in list order, with x_ij and
// grad W bitwise those of the list-ordered PairKernelCache; lanes past the last target hold none;
// a group's rows run to its longest count and the padding below it is valid to read (neighbour 0,
// zeros); W in list order and per kept pair when asked for. Then a list that grows (the storage reallocates) and an
// empty one. 1D, 2D and 3D, a Verlet skin so that the list holds pairs beyond the support.

#include "TestCommon.hpp"

#include <spsph/core/Lattice.hpp>
#include <spsph/core/SmoothingKernel.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/PairKernelCache.hpp>
#include <spsph/kernels/SlicedPairCache.hpp>

#include <algorithm>
#include <cmath>

namespace {

using spsph::Real;
using Exec = Kokkos::DefaultExecutionSpace;
using MS = Exec::memory_space;

template <int Dim>
void check_sliced_cache(int side, Real skin) {
  constexpr int L = spsph::SlicedPairCache<Dim, MS>::lanes;
  spsph::LatticeBlock<Dim> block;
  for (int d = 0; d < Dim; ++d) block.count[d] = side;
  block.count[Dim - 1] = side + 1;  // not a multiple of 8 targets
  block.spacing = 0.1;
  block.density = 1000;
  auto nodes = spsph::make_lattice_nodes<Dim, MS>(block);
  spsph::jitter_positions(nodes.position, 0.2 * block.spacing, 11);
  const std::size_t N = nodes.size();
  ASSERT_NE(N % L, 0u);
  const spsph::CubicSplineKernel<Dim> kernel(1.3 * block.spacing);
  Exec exec;
  const auto list = spsph::find_neighbours(exec, nodes.position, nodes.position, skin * kernel.support_radius(),
                                           spsph::SelfPairs::Include);
  spsph::PairKernelCache<Dim, MS> reference;
  spsph::update_pair_kernel_cache(exec, list, nodes.position, nodes.position, kernel, reference, true);
  spsph::SlicedPairCache<Dim, MS> sliced;
  spsph::update_sliced_pair_cache(exec, list, nodes.position, nodes.position, kernel, sliced, true);
  exec.fence();
  ASSERT_EQ(sliced.targets, N);
  ASSERT_EQ(sliced.num_groups(), (N + L - 1) / L);
  const auto offsets = spsph::test::to_host(list.offsets);
  const auto nb = spsph::test::to_host(list.neighbours);
  const auto ref_x = spsph::test::to_host(reference.xij), ref_dw = spsph::test::to_host(reference.grad_w);
  const auto ref_w = spsph::test::to_host(reference.w);
  const auto group_offset = spsph::test::to_host(sliced.group_offset);
  const auto group_rows = spsph::test::to_host(sliced.group_rows);
  const auto count = spsph::test::to_host(sliced.count);
  const auto neighbour = spsph::test::to_host(sliced.neighbour);
  const auto x = spsph::test::to_host(sliced.xij), dw = spsph::test::to_host(sliced.grad_w);
  const auto w = spsph::test::to_host(sliced.w);
  const auto w_pair = spsph::test::to_host(sliced.w_pair);
  std::size_t kept = 0, skipped = 0, wrong = 0;
  for (std::size_t g = 0; g < sliced.num_groups(); ++g) {
    int longest = 0, longest_list = 0;
    for (int l = 0; l < L; ++l) {
      const std::size_t i = g * L + l;
      if (i >= N) {
        EXPECT_EQ(count(i), 0) << "lane past the last target";
        continue;
      }
      int c = 0;
      for (int k = offsets(i); k < offsets(i + 1); ++k) {
        wrong += !(w(k) == ref_w(k));
        bool inside = false;
        for (int d = 0; d < Dim; ++d) inside = inside || ref_dw(k, d) != 0;
        if (!inside) {
          ++skipped;
          continue;
        }
        const int row = group_offset(g) + c++;
        wrong += neighbour(row * L + l) != nb(k) || !(w_pair(row, l) == ref_w(k));
        for (int d = 0; d < Dim; ++d)
          wrong += !(x(row, d, l) == ref_x(k, d) && dw(row, d, l) == ref_dw(k, d) &&
                     std::signbit(dw(row, d, l)) == std::signbit(ref_dw(k, d)));
      }
      EXPECT_EQ(count(i), c) << "target " << i;
      kept += c;
      longest = std::max(longest, c);
      longest_list = std::max(longest_list, offsets(i + 1) - offsets(i));
    }
    EXPECT_EQ(group_rows(g), longest) << "group " << g;
    EXPECT_EQ(group_offset(g + 1) - group_offset(g), longest_list)
        << "group " << g << ": room for its longest list row";
    for (int l = 0; l < L; ++l)  // the padding the loops read, masked
      for (int row = group_offset(g) + count(g * L + l); row < group_offset(g) + group_rows(g); ++row) {
        wrong += neighbour(row * L + l) != 0 || w_pair(row, l) != 0;
        for (int d = 0; d < Dim; ++d) wrong += x(row, d, l) != 0 || dw(row, d, l) != 0;
      }
  }
  EXPECT_EQ(wrong, 0u);
  EXPECT_GT(skipped, N) << "the self pairs and the skin's pairs are dropped";
  EXPECT_GT(kept, 3 * N);
  EXPECT_EQ(kept + skipped, list.num_pairs());
}

TEST(SlicedPairCache, HoldsTheListsPairsWithNonZeroGradient1D) { check_sliced_cache<1>(37, 1.3); }
TEST(SlicedPairCache, HoldsTheListsPairsWithNonZeroGradient2D) { check_sliced_cache<2>(11, 1.3); }
TEST(SlicedPairCache, HoldsTheListsPairsWithNonZeroGradient3D) { check_sliced_cache<3>(5, 1.2); }

// A longer list into the same cache (more rows than its storage), then fewer targets, then none.
TEST(SlicedPairCache, RefillsForALongerListAndForNoTargets) {
  constexpr int D = 2;
  spsph::LatticeBlock<D> block;
  block.count = {9, 7};
  block.spacing = 0.1;
  block.density = 1000;
  auto nodes = spsph::make_lattice_nodes<D, MS>(block);
  const spsph::CubicSplineKernel<D> kernel(1.2 * block.spacing);
  Exec exec;
  spsph::SlicedPairCache<D, MS> sliced;
  const auto short_list = spsph::find_neighbours(exec, nodes.position, nodes.position, kernel.support_radius());
  spsph::update_sliced_pair_cache(exec, short_list, nodes.position, nodes.position, kernel, sliced);
  const std::size_t rows_before = sliced.capacity_rows();
  EXPECT_TRUE(sliced.w.extent(0) == 0 && sliced.w_pair.extent(0) == 0) << "no W unless asked for";
  const auto long_list = spsph::find_neighbours(exec, nodes.position, nodes.position, 2 * kernel.support_radius());
  spsph::update_sliced_pair_cache(exec, long_list, nodes.position, nodes.position, kernel, sliced);
  exec.fence();
  EXPECT_GT(sliced.capacity_rows(), rows_before);
  // Every kept pair of the longer list lies within the support: the same pairs as the short list's.
  const auto count = spsph::test::to_host(sliced.count);
  spsph::SlicedPairCache<D, MS> fresh;
  spsph::update_sliced_pair_cache(exec, short_list, nodes.position, nodes.position, kernel, fresh);
  const auto count_fresh = spsph::test::to_host(fresh.count);
  for (std::size_t i = 0; i < nodes.size(); ++i) EXPECT_EQ(count(i), count_fresh(i)) << "target " << i;
  spsph::VectorField<D, MS> none("none", 0);
  const auto empty = spsph::find_neighbours(exec, none, none, kernel.support_radius());
  spsph::update_sliced_pair_cache(exec, empty, none, none, kernel, sliced);
  EXPECT_EQ(sliced.targets, 0u);
  EXPECT_EQ(sliced.num_groups(), 0u);
  EXPECT_THROW(spsph::update_sliced_pair_cache(exec, short_list, none, nodes.position, kernel, sliced),
               std::invalid_argument);
}

}  // namespace
