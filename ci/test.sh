#!/usr/bin/env bash
# Bootstraps the dependencies, configures build/<preset> (default: openmp), builds everything with
# warnings as errors, and runs the ctest suite without the whole-case runs (label `case`). Exits
# non-zero on any failure.
#
#   ./ci/test.sh                 the openmp preset (Release, Serial+OpenMP backends under test)
#   ./ci/test.sh serial          ... or serial / debug (ASan+UBSan)
#   ./ci/test.sh --with-cases    also the whole-case runs (ctest -L case: collapses, slopes, water and
#                                debris flow against the thesis; over an hour on 2 cores) and the
#                                validation report's assertions (-L validation, tools/validate_all.py)
#
# Left out by default because CI must finish in 90 minutes on a 2-core machine and the whole-case
# runs alone take longer; the golden runs (label `golden`) still catch any change in their output.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
with_cases=0 preset=openmp
for arg in "$@"; do
  case "$arg" in
    --with-cases) with_cases=1 ;;
    -*) echo "test.sh: unknown option '$arg' (expected --with-cases)" >&2; exit 2 ;;
    *) preset=$arg ;;
  esac
done
case "$preset" in
  openmp|serial|debug) ;;
  cuda) echo "test.sh: the cuda preset is compile-only here; use ./ci/cuda-check.sh" >&2; exit 2 ;;
  *) echo "test.sh: unknown preset '$preset' (expected openmp, serial or debug)" >&2; exit 2 ;;
esac
jobs=${SPSPH_JOBS:-$(nproc)}

roots=$(./ci/bootstrap.sh)
kokkos_root=$(sed -n 's/^KOKKOS_OPENMP_ROOT=//p' <<<"$roots")

echo "== configure ($preset, Kokkos at $kokkos_root)"
cmake --preset "$preset" -DKokkos_ROOT="$kokkos_root" > "build-$preset.configure.log" 2>&1 ||
  { cat "build-$preset.configure.log"; exit 1; }
rm -f "build-$preset.configure.log"
t0=$(date +%s)
echo "== build"
cmake --build "build/$preset" -j "$jobs"
t1=$(date +%s)
echo "== built in $((t1 - t0)) s; test$([ $with_cases = 1 ] && echo ", whole-case runs included" || echo " (without the whole-case runs: --with-cases)")"
exclude=(-LE '^(case|validation)$')
[ $with_cases = 1 ] && exclude=()
# Two OpenMP threads on this 2-core machine; determinism tests set their own counts.
# Passive waiting: ctest runs two test processes at once on two cores, and spinning OpenMP threads
# of one would starve the other (the viscoplastic slope test took 70 s instead of 54 s).
OMP_NUM_THREADS=${OMP_NUM_THREADS:-2} OMP_PROC_BIND=${OMP_PROC_BIND:-false} OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive} \
  ctest --test-dir "build/$preset" --output-on-failure -j "$jobs" --timeout 600 "${exclude[@]}"
echo "== tested in $(($(date +%s) - t1)) s"
