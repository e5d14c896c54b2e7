#!/usr/bin/env bash
# The openmp-native preset (SPSPH_CPU_ARCH, cmake/CpuArch.cmake), configured in its own build
# directories: for this machine's CPU (build/native-check, -march=native) and for x86-64-v3
# (build/v3-check, AVX2) where the CPU runs it. For each: builds the app and checks that the flags
# reached the compiler, that `spsph info` says so, and that the app gives bitwise the portable
# build's results, i.e. the digests of the 32 golden runs (tests/golden). The claim checked is
# CpuArch.cmake's: -march with -ffp-contract=off changes speed, not results. With AVX-512 or AVX2 a
# build runs the Standard SPH stage loop and the Stress-Particle node loop's viscosity 8 or 4 nodes
# at a time (core/LaneSimd.hpp), which the portable build never compiles: their unit tests (the
# loops and their sliced pair cache against the scalar loops and brute forces) are built and run here too.
#
#   ci/native-check.sh           what .ci/run calls
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
[ $# -eq 0 ] || { echo "native-check.sh: no options expected (got '$*')" >&2; exit 2; }
jobs=${SPSPH_JOBS:-$(nproc)}
roots=$(./ci/bootstrap.sh)
kokkos_root=$(sed -n 's/^KOKKOS_OPENMP_ROOT=//p' <<<"$roots")
lane_tests=(TestStandardSphRates TestSlicedPairCache TestStressParticleStage TestStressParticleDensity)
cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo 2>/dev/null | head -n 1)

# check_arch ARCH BUILD_DIR LANES CPU_FLAG: build for -march=ARCH; where this CPU has CPU_FLAG,
# `spsph info` must report LANES SIMD lanes.
check_arch() {
  local arch=$1 build=$2 lanes=$3 flag=$4
  echo "== configure (openmp-native, SPSPH_CPU_ARCH=$arch, in $build, Kokkos at $kokkos_root)"
  cmake --preset openmp-native -B "$build" -DKokkos_ROOT="$kokkos_root" -DSPSPH_CPU_ARCH="$arch" \
    -DSPSPH_ENABLE_TESTS=ON -DSPSPH_ENABLE_BENCH=OFF > build-native-check.configure.log 2>&1 ||
    { cat build-native-check.configure.log; exit 1; }
  rm -f build-native-check.configure.log
  local t0 app info t work
  t0=$(date +%s)
  cmake --build "$build" -j "$jobs" --target spsph "${lane_tests[@]}"
  app=$build/apps/spsph
  grep -q -- "-march=$arch -ffp-contract=off" "$build/apps/CMakeFiles/spsph.dir/flags.make" ||
    { echo "native-check: the app was not compiled with -march=$arch -ffp-contract=off" >&2; exit 1; }
  info=$("$app" info)
  grep -q "compiled for *-march=$arch" <<<"$info" ||
    { echo "native-check: 'spsph info' does not name -march=$arch:" >&2; echo "$info" >&2; exit 1; }
  if grep -qw "$flag" /proc/cpuinfo 2>/dev/null; then
    grep -q "SIMD lanes *$lanes " <<<"$info" ||
      { echo "native-check: this CPU has $flag but 'spsph info' does not report $lanes SIMD lanes:" >&2; echo "$info" >&2; exit 1; }
  fi
  echo "== $(grep "SIMD lanes" <<<"$info" | sed 's/^ *//'); the lane loops' unit tests"
  for t in "${lane_tests[@]}"; do
    OMP_NUM_THREADS=2 OMP_WAIT_POLICY=passive "$build/tests/$t" --gtest_brief=1 || { echo "native-check: $t failed" >&2; exit 1; }
  done
  echo "== built in $(($(date +%s) - t0)) s for -march=$arch (${cpu:-this CPU}); the golden runs"
  work=$(mktemp -d)
  if tests/golden/check_golden.sh "$app" "$work"; then
    rm -rf "$work"
    echo "native-check: the app built for -march=$arch reproduces the golden runs bitwise"
  else
    echo "native-check: the app built for -march=$arch differs from the golden runs (runs and diffs kept in $work)" >&2
    exit 1
  fi
}

# This CPU (on an AVX-512 CPU: the lane loops 8 nodes at a time), then x86-64-v3 (AVX2: 4 at a time).
check_arch native build/native-check 8 avx512f
if grep -qw avx2 /proc/cpuinfo 2>/dev/null; then
  check_arch x86-64-v3 build/v3-check 4 avx2
else
  echo "native-check: this CPU has no AVX2; the x86-64-v3 build is skipped"
fi
