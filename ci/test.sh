#!/usr/bin/env bash
# Bootstraps the dependencies, configures build/<preset> (default: openmp), builds everything with
# warnings as errors, and runs the whole ctest suite. Exits non-zero on any failure.
#
#   ./ci/test.sh            the openmp preset (Release, Serial+OpenMP backends under test)
#   ./ci/test.sh serial     ... or serial / debug (ASan+UBSan)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
preset=${1:-openmp}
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
echo "== build"
cmake --build "build/$preset" -j "$jobs"
echo "== test"
# Two OpenMP threads on this 2-core machine; determinism tests set their own counts.
# Passive waiting: ctest runs two test processes at once on two cores, and spinning OpenMP threads
# of one would starve the other (the viscoplastic slope test took 70 s instead of 54 s).
OMP_NUM_THREADS=${OMP_NUM_THREADS:-2} OMP_PROC_BIND=${OMP_PROC_BIND:-false} OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive} \
  ctest --test-dir "build/$preset" --output-on-failure -j "$jobs" --timeout 600
