#!/usr/bin/env bash
# Porting check: builds Kokkos 3.4.1 for CUDA (sm_80) + OpenMP with the project's patches, then
# configures the cuda preset and compiles with nvcc_wrapper. Needs nvcc, not a GPU; nothing is run.
#
#   ci/cuda-check.sh          the libraries, the app (spsph) and the benchmarks (spsph-bench): every
#                             solver, kernel and material instantiated for CUDA (what CI runs)
#   ci/cuda-check.sh --all    every target, the unit-test binaries too (for ci/device-check.sh on a
#                             GPU; about twice as long)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
targets=(--target spsph spsph-bench)
for arg in "$@"; do
  case "$arg" in
    --all) targets=() ;;
    *) echo "cuda-check.sh: unknown option '$arg' (expected --all)" >&2; exit 2 ;;
  esac
done
jobs=${SPSPH_JOBS:-$(nproc)}
export PATH="/usr/local/cuda/bin:$PATH"
command -v nvcc > /dev/null || { echo "cuda-check.sh: nvcc not found" >&2; exit 2; }

roots=$(./ci/bootstrap.sh --cuda)
cuda_root=$(sed -n 's/^KOKKOS_CUDA_ROOT=//p' <<<"$roots")

echo "== configure (cuda, Kokkos at $cuda_root)"
cmake --preset cuda -DKokkos_ROOT="$cuda_root" -DCMAKE_CXX_COMPILER="$cuda_root/bin/nvcc_wrapper" \
  > build-cuda.configure.log 2>&1 || { cat build-cuda.configure.log; exit 1; }
rm -f build-cuda.configure.log
t0=$(date +%s)
echo "== build (compile only: no GPU on this machine): ${targets[*]:-every target}"
cmake --build build/cuda -j "$jobs" "${targets[@]}"
echo "cuda-check: ${targets[*]:-every target} compiled in $(($(date +%s) - t0)) s with $(nvcc --version | tail -n 2 | head -n 1)"
