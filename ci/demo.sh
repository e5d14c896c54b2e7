#!/usr/bin/env bash
# Bootstraps, builds the openmp preset, and runs the main job: for now `spsph info` and a short
# neighbour benchmark on a 1e4-particle jittered lattice (the solver issue adds the default case).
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
echo "== neighbour search and a pair loop, 1e4 particles (full sweep: ./build/openmp/bench/spsph-bench)"
./build/openmp/bench/spsph-bench --benchmark_filter='/10000/' --benchmark_min_time=0.2
