#!/usr/bin/env bash
# The openmp-native preset (SPSPH_CPU_ARCH=native, cmake/CpuArch.cmake), configured in its own build
# directory (build/native-check): builds the app for this machine's CPU and checks that the flags
# reached the compiler, that `spsph info` says so, and that the app gives bitwise the portable
# build's results, i.e. the digests of the 32 golden runs (tests/golden). The claim checked is
# CpuArch.cmake's: -march with -ffp-contract=off changes speed, not results. On a CPU with AVX-512
# the build runs the Standard SPH stage loop 8 targets at a time (core/LaneSimd.hpp), which the
# portable build never compiles: its unit tests (the loop and its sliced pair cache against the
# scalar loop and a brute force) are built and run here too.
#
#   ci/native-check.sh           what .ci/run calls
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
[ $# -eq 0 ] || { echo "native-check.sh: no options expected (got '$*')" >&2; exit 2; }
jobs=${SPSPH_JOBS:-$(nproc)}
roots=$(./ci/bootstrap.sh)
kokkos_root=$(sed -n 's/^KOKKOS_OPENMP_ROOT=//p' <<<"$roots")
build=build/native-check

echo "== configure (openmp-native in $build, Kokkos at $kokkos_root)"
cmake --preset openmp-native -B "$build" -DKokkos_ROOT="$kokkos_root" -DSPSPH_ENABLE_TESTS=ON \
  -DSPSPH_ENABLE_BENCH=OFF > build-native-check.configure.log 2>&1 || { cat build-native-check.configure.log; exit 1; }
rm -f build-native-check.configure.log
t0=$(date +%s)
lane_tests=(TestStandardSphRates TestSlicedPairCache)
cmake --build "$build" -j "$jobs" --target spsph "${lane_tests[@]}"
app=$build/apps/spsph
grep -q -- "-march=native -ffp-contract=off" "$build/apps/CMakeFiles/spsph.dir/flags.make" ||
  { echo "native-check: the app was not compiled with -march=native -ffp-contract=off" >&2; exit 1; }
info=$("$app" info)
grep -q "compiled for *-march=native" <<<"$info" || { echo "native-check: 'spsph info' does not name -march=native:" >&2; echo "$info" >&2; exit 1; }
if grep -qw avx512f /proc/cpuinfo 2>/dev/null; then
  grep -q "SIMD lanes *8" <<<"$info" || { echo "native-check: this CPU has AVX-512 but 'spsph info' reports no SIMD lanes:" >&2; echo "$info" >&2; exit 1; }
fi
echo "== $(grep "SIMD lanes" <<<"$info" | sed 's/^ *//'); the stage loop's unit tests"
for t in "${lane_tests[@]}"; do
  OMP_NUM_THREADS=2 OMP_WAIT_POLICY=passive "$build/tests/$t" --gtest_brief=1 || { echo "native-check: $t failed" >&2; exit 1; }
done
cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo 2>/dev/null | head -n 1)
echo "== built in $(($(date +%s) - t0)) s for ${cpu:-this CPU}; the golden runs"
work=$(mktemp -d)
if tests/golden/check_golden.sh "$app" "$work"; then
  rm -rf "$work"
  echo "native-check: the app built for this CPU reproduces the golden runs bitwise"
else
  echo "native-check: the app built for this CPU differs from the golden runs (runs and diffs kept in $work)" >&2
  exit 1
fi
