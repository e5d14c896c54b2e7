#pragma once
// A sum over particles whose result does not depend on the thread count or the backend: the
// particles are cut into fixed blocks of `deterministic_sum_block` consecutive indices, each block
// is summed in index order by one thread, and the block sums are added in block order on the host.
// (A parallel_reduce adds in an order that depends on how the range is split among threads, so
// its last digits change between 1 and 2 OpenMP threads.) The cost is one pass over the particles
// and a copy of n / 1024 doubles.

#include <spsph/core/Types.hpp>

#include <Kokkos_Core.hpp>

#include <cstddef>
#include <string>

namespace spsph {

constexpr std::size_t deterministic_sum_block = 1024;

/// sum_{i < n} term(i), the same to the last bit for any thread count and backend (up to the
/// compiler contracting a * b + c differently for the device).
template <class ExecSpace, class Term>
double deterministic_sum(const ExecSpace& exec, const char* label, std::size_t n, const Term& term) {
  const std::size_t blocks = (n + deterministic_sum_block - 1) / deterministic_sum_block;
  // Every block is written below: no zero-filling pass (a kernel of its own, per call and step).
  Kokkos::View<double*, typename ExecSpace::memory_space> partial(
      Kokkos::view_alloc(std::string(label), Kokkos::WithoutInitializing), blocks);
  Kokkos::parallel_for(
      label, Kokkos::RangePolicy<ExecSpace>(exec, 0, blocks), KOKKOS_LAMBDA(const std::size_t b) {
        const std::size_t end = (b + 1) * deterministic_sum_block < n ? (b + 1) * deterministic_sum_block : n;
        double sum = 0;
        for (std::size_t i = b * deterministic_sum_block; i < end; ++i) sum += term(i);
        partial(b) = sum;
      });
  const auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), partial);
  double total = 0;
  for (std::size_t b = 0; b < blocks; ++b) total += host(b);
  return total;
}

}  // namespace spsph
