#!/usr/bin/env bash
# Bootstraps, builds the openmp preset, and runs the main job: `spsph info`, the built-in default
# case (1D steel bar, Standard SPH with AV) and a short benchmark on 1e4 particles.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
jobs=${SPSPH_JOBS:-$(nproc)}
roots=$(./ci/bootstrap.sh)
kokkos_root=$(sed -n 's/^KOKKOS_OPENMP_ROOT=//p' <<<"$roots")
cmake --preset openmp -DKokkos_ROOT="$kokkos_root" > /dev/null
cmake --build build/openmp -j "$jobs" --target spsph spsph-bench > /dev/null
export OMP_PROC_BIND=${OMP_PROC_BIND:-false}
echo "== build/openmp/apps/spsph info"
./build/openmp/apps/spsph info
echo
echo "== ./build/openmp/apps/spsph run   (the default case; list them all with: spsph cases)"
./build/openmp/apps/spsph run --out out/demo
echo
echo "== neighbour search, a pair loop and a whole step, 1e4 particles (full sweep: ./build/openmp/bench/spsph-bench)"
./build/openmp/bench/spsph-bench --benchmark_filter='/10000/' --benchmark_min_time=0.2
