#pragma once
// Which per-step pair cache a phase's stage loops read for a node -> node list: 8 targets' pairs
// side by side (SlicedPairCache.hpp) where this build runs those loops 8 or 4 targets at a time
// (SPSPH_LANE_SIMD, host threads: the Standard SPH stage loop, StandardSphRatesLanes.hpp, and the
// artificial viscosity of the Stress-Particle node loop, StressParticleStageLanes.hpp), else in
// the list's own order (PairKernelCache.hpp), where the sliced layout alone measured slower: its
// fill costs more than a scalar loop saves (bench/README: "Eight nodes per loop").

#include <spsph/core/LaneSimd.hpp>
#include <spsph/core/Types.hpp>
#include <spsph/kernels/PairKernelCache.hpp>
#include <spsph/kernels/SlicedPairCache.hpp>

#include <type_traits>

namespace spsph {

template <class ExecSpace, int Dim>
using StagePairCache = std::conditional_t<SPSPH_LANE_SIMD && runs_on_host<ExecSpace>(),
                                          SlicedPairCache<Dim, typename ExecSpace::memory_space>,
                                          PairKernelCache<Dim, typename ExecSpace::memory_space>>;

/// Whether `Cache` is the sliced layout (whose W_ij the loops over 8 targets read per kept pair).
template <class Cache>
inline constexpr bool is_sliced_pair_cache = false;
template <int Dim, class MemorySpace>
inline constexpr bool is_sliced_pair_cache<SlicedPairCache<Dim, MemorySpace>> = true;

}  // namespace spsph
