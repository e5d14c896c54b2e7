#pragma once
// Contiguous blocks of targets, one per host thread, for the CPU forms of list building that need
// no atomics (the blocked neighbour search, the blocked transpose): block b holds the targets
// [begin(b), end(b)), in order, so concatenating the blocks' results in block order gives the same
// list for any thread count.

#include <spsph/core/Types.hpp>

#include <algorithm>
#include <cstdint>

namespace spsph {

struct TargetBlocks {
  std::int64_t targets = 0;
  int count = 1;

  KOKKOS_INLINE_FUNCTION std::int64_t begin(int b) const { return targets * b / count; }
  KOKKOS_INLINE_FUNCTION std::int64_t end(int b) const { return targets * (b + 1) / count; }
};

/// `targets` cut into one block per thread of `exec` (at most 64, at least 1, never more blocks
/// than targets); `wanted` > 0 asks for that many instead (tests).
template <class ExecSpace>
TargetBlocks target_blocks(const ExecSpace& exec, std::int64_t targets, int wanted = 0) {
  const std::int64_t n = wanted > 0 ? wanted : std::min<std::int64_t>(exec.concurrency(), 64);
  return {targets, static_cast<int>(std::max<std::int64_t>(1, std::min(n, targets)))};
}

}  // namespace spsph
