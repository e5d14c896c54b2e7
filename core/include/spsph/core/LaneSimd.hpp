#pragma once
// SIMD lanes for host loops that advance several targets together, one per lane (the Standard SPH
// stage loop over a SlicedPairCache, StandardSphRatesLanes.hpp). Written with GCC's vector
// extensions: each lane does, operation by operation, what the scalar loop does for its target
// (IEEE double, no reassociation, no fused multiply-add: spsph compiles with -ffp-contract=off), so
// the results are bitwise those of the scalar loop.
//
// Enabled only where it was measured to pay (bench/README: "Eight nodes per loop"), with GCC:
//   AVX-512 (e.g. SPSPH_CPU_ARCH=native on such a CPU, cmake/CpuArch.cmake): 8 lanes of 512 bits;
//   AVX2 (e.g. SPSPH_CPU_ARCH=x86-64-v3): 4 lanes of 256 bits.
// The default x86-64 target (SSE2), clang and nvcc keep the scalar loop: 8 lanes compiled for SSE2
// or AVX2 ran 2-3x slower than it in a model of the loop.

#if defined(__GNUC__) && !defined(__clang__) && !defined(__CUDACC__) && (defined(__AVX512F__) || defined(__AVX2__))
#define SPSPH_LANE_SIMD 1
#else
#define SPSPH_LANE_SIMD 0
#endif

#if SPSPH_LANE_SIMD
namespace spsph::simd {

#if defined(__AVX512F__)
constexpr int lanes = 8;
#else
constexpr int lanes = 4;
#endif
typedef double Reals __attribute__((vector_size(8 * lanes)));
typedef long long Masks __attribute__((vector_size(8 * lanes)));  // -1 (all bits) where true, 0 where false

/// |x| per lane, bit for bit what fabs gives (the sign bit cleared, -0 and NaN included).
inline Reals abs(Reals x) { return (Reals)((Masks)x & (Masks{} + 0x7fffffffffffffffLL)); }

}  // namespace spsph::simd
#endif
