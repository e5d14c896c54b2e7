#pragma once
// SIMD lanes for host loops that advance 8 targets together, one per lane (the Standard SPH stage
// loop over a SlicedPairCache, StandardSphRatesLanes.hpp). Written with GCC's vector extensions:
// each lane does, operation by operation, what the scalar loop does for its target (IEEE double,
// no reassociation, no fused multiply-add: spsph compiles with -ffp-contract=off), so the results
// are bitwise those of the scalar loop.
//
// Enabled only where it was measured to pay: 512-bit vectors (a build for an AVX-512 CPU, e.g.
// SPSPH_CPU_ARCH=native on one, cmake/CpuArch.cmake) with GCC. With SSE2 or AVX2 the same code
// ran 2-3x slower than the scalar loop in a model of the loop (bench/README: "Eight targets per
// loop"); nvcc and clang builds keep the scalar loop.

#if defined(__AVX512F__) && defined(__GNUC__) && !defined(__clang__) && !defined(__CUDACC__)
#define SPSPH_LANE_SIMD 1
#else
#define SPSPH_LANE_SIMD 0
#endif

#if SPSPH_LANE_SIMD
namespace spsph::simd {

constexpr int lanes = 8;
typedef double Real8 __attribute__((vector_size(64)));
typedef long long Mask8 __attribute__((vector_size(64)));  // -1 (all bits) where true, 0 where false

/// |x| per lane, bit for bit what fabs gives (the sign bit cleared, -0 and NaN included).
inline Real8 abs(Real8 x) { return (Real8)((Mask8)x & (Mask8{} + 0x7fffffffffffffffLL)); }

}  // namespace spsph::simd
#endif
