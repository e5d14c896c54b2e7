// shifted_counts_to_offsets against std::partial_sum: the offsets of rows with random counts (empty
// rows included), one row, no rows, and many rows (more than one scan chunk per thread).

#include "TestCommon.hpp"

#include <spsph/kernels/RowOffsets.hpp>

#include <numeric>
#include <vector>

namespace {

template <class B>
class RowOffsetsTest : public ::testing::Test {
 protected:
  using MS = typename B::memory_space;
  using Exec = typename B::exec_space;

  /// Stores `counts` shifted by one slot, scans, and checks every offset and the total.
  static void expect_offsets_of(const std::vector<int>& counts) {
    const std::size_t n = counts.size();
    spsph::IndexField<MS> offsets("offsets", n + 1);
    auto host = Kokkos::create_mirror_view(offsets);
    host(0) = 0;
    for (std::size_t r = 0; r < n; ++r) host(r + 1) = counts[r];
    Kokkos::deep_copy(offsets, host);
    const int total = spsph::shifted_counts_to_offsets(Exec(), "test::row_offsets", offsets, n);
    Kokkos::deep_copy(host, offsets);
    std::vector<int> expected(n + 1, 0);
    std::partial_sum(counts.begin(), counts.end(), expected.begin() + 1);
    EXPECT_EQ(total, expected[n]);
    for (std::size_t r = 0; r <= n; ++r) ASSERT_EQ(host(r), expected[r]) << "row " << r << " of " << n;
  }
};

TYPED_TEST_SUITE(RowOffsetsTest, spsph::test::BackendsInDims<1>, spsph::test::BackendName);

TYPED_TEST(RowOffsetsTest, RandomCountsWithEmptyRows) {
  spsph::test::Random rng(11);
  std::vector<int> counts(1000);
  for (auto& c : counts) c = rng.uniform() < 0.2 ? 0 : static_cast<int>(40 * rng.uniform());
  this->expect_offsets_of(counts);
}

TYPED_TEST(RowOffsetsTest, ManyRows) {
  std::vector<int> counts(200000);
  for (std::size_t r = 0; r < counts.size(); ++r) counts[r] = static_cast<int>(r % 7);
  this->expect_offsets_of(counts);
}

TYPED_TEST(RowOffsetsTest, OneRowAndNoRows) {
  this->expect_offsets_of({5});
  this->expect_offsets_of({0});
  this->expect_offsets_of({});
}

}  // namespace
