#!/usr/bin/env bash
# The one-shot GPU check (issue 14), for the day a GPU is lent: about 8 minutes on one H100.
#
#   ci/device-check.sh [--out DIR] [--steps N] [--cases a,b,...] [--cuda-build DIR] [--openmp-build DIR]
#                      [--stand-in]
#
# 1. finds the GPU (nvidia-smi); without one it says so and exits 77, unless --stand-in;
# 2. checks the CUDA build (default build/cuda, from ci/cuda-check.sh --all on a machine with nvcc, carried
#    to the GPU machine with build/openmp) and its shared libraries;
# 3. runs the unit-test binaries of the CUDA build (every backend it has, CUDA included);
# 4. runs every bundled case (or --cases) for N steps (default 20) with the CUDA build and with the
#    OpenMP build and compares the two outputs: spsph compare --rtol 1e-10 (the target: equal
#    within 1e-10 relative, on each dataset's scale);
# 5. runs spsph-bench at 1e5, 1e6 and 1e7 nodes (SPSPH_BENCH_LARGE=1): pairs/s of the Standard SPH
#    stage loop, node-steps/s and bytes of device memory per node of each method.
# Everything goes to DIR (default device-check-out/); DIR/summary.txt is the report.
#
# --stand-in runs the same logic without a GPU, with the OpenMP build in the CUDA build's place (one
# thread against two), a few steps and small benchmark sizes: how the script itself is tested
# (ctest ci.device_check_stand_in). Its figures say nothing about a GPU.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
out=device-check-out steps=20 cases= cuda_build=build/cuda openmp_build=build/openmp stand_in=0
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --cases) cases=$2; shift 2 ;;
    --cuda-build) cuda_build=$2; shift 2 ;;
    --openmp-build) openmp_build=$2; shift 2 ;;
    --stand-in) stand_in=1; shift ;;
    -h|--help) sed -n '2,22p' "$0"; exit 0 ;;
    *) echo "device-check.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
case "$steps" in ''|*[!0-9]*) echo "device-check.sh: --steps needs a whole number (got '$steps')" >&2; exit 2 ;; esac
start=$(date +%s)
mkdir -p "$out"
out=$(cd "$out" && pwd)
summary=$out/summary.txt
: > "$summary"
say() { echo "$*" | tee -a "$summary"; }
failures=0
fail() { say "FAIL: $*"; failures=$((failures + 1)); }

# --- 1. the GPU ------------------------------------------------------------------------------------
gpus=$(nvidia-smi -L 2> /dev/null | grep -c '^GPU ' || true)
if [ "${gpus:-0}" -gt 0 ]; then
  say "GPU: $(nvidia-smi -L | head -n 1)"
  nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader >> "$summary" 2>&1 || true
elif [ $stand_in = 1 ]; then
  say "no NVIDIA GPU: stand-in run, the OpenMP build takes the CUDA build's place (figures say nothing about a GPU)"
  cuda_build=$openmp_build
else
  say "device-check: no NVIDIA GPU found (nvidia-smi -L lists none); nothing was run. On a machine with a GPU run"
  say "  ci/device-check.sh; to test this script without one: ci/device-check.sh --stand-in"
  exit 77
fi

# --- 2. the builds -----------------------------------------------------------------------------------
for build in "$cuda_build" "$openmp_build"; do
  [ -x "$build/apps/spsph" ] || {
    say "device-check: $build/apps/spsph missing: build it first (ci/cuda-check.sh for build/cuda, ci/test.sh for build/openmp)"
    exit 2
  }
done
device=$cuda_build/apps/spsph host=$openmp_build/apps/spsph
for exe in "$device" "$host" "$cuda_build/bench/spsph-bench"; do
  [ -x "$exe" ] || continue
  missing=$(ldd "$exe" 2> /dev/null | grep 'not found' | awk '{print $1}' | tr '\n' ' ')
  [ -z "$missing" ] || fail "$exe: shared libraries not found on this machine: $missing"
done
say "device build: $("$device" info 2>&1 | grep -iE 'backend|kokkos' | head -n 3 | tr '\n' ';')"
if [ $stand_in = 1 ]; then device_env=(env OMP_NUM_THREADS=1) host_env=(env OMP_NUM_THREADS=2)
else device_env=(env) host_env=(env); fi

# --- 3. unit tests on the device ---------------------------------------------------------------------
say "== unit tests ($cuda_build/tests)"
whole_case="TestBundledCases TestCollapseCases TestStressParticleSlopes"
tests_run=0
for t in "$cuda_build"/tests/Test*; do
  name=$(basename "$t")
  [ -x "$t" ] && [ -f "$t" ] || continue
  case " $whole_case " in *" $name "*) continue ;; esac
  [ $stand_in = 1 ] && [ $tests_run -ge 3 ] && break  # the stand-in only proves the loop
  tests_run=$((tests_run + 1))
  if timeout 300 "${device_env[@]}" "$t" --gtest_brief=1 > "$out/unit_$name.log" 2>&1; then
    say "  $name: passed"
  else
    fail "unit tests $name (log: $out/unit_$name.log)"
  fi
done
[ $tests_run -gt 0 ] || fail "no unit-test binaries in $cuda_build/tests: build them with ci/cuda-check.sh --all"

# --- 4. bundled cases, device against OpenMP ---------------------------------------------------------
say "== bundled cases, $steps steps, device against OpenMP (spsph compare --rtol 1e-10)"
if [ -n "$cases" ]; then list=$(tr ',' ' ' <<< "$cases"); else list=$("$host" cases | awk '/^  [a-z0-9_]+$/ {print $1}'); fi
mkdir -p "$out/cases"
for c in $list; do
  for side in device host; do
    if [ $side = device ]; then exe=$device env_=("${device_env[@]}"); else exe=$host env_=("${host_env[@]}"); fi
    timeout 120 "${env_[@]}" "$exe" run "$c" --max-steps "$steps" --out "$out/cases/$side/$c" --overwrite --quiet \
      > "$out/cases/$side.$c.log" 2>&1
    echo $? > "$out/cases/$side.$c.rc"  # 3: diverged within the steps; both sides must agree
  done
  rc_d=$(cat "$out/cases/device.$c.rc") rc_h=$(cat "$out/cases/host.$c.rc")
  if [ "$rc_d" != "$rc_h" ]; then
    fail "$c: the device run exited $rc_d, the OpenMP run $rc_h (logs in $out/cases/)"
    continue
  fi
  if [ ! -f "$out/cases/device/$c/output.h5" ]; then
    say "  $c: both runs exited $rc_d without output"
    continue
  fi
  "$host" compare "$out/cases/host/$c/output.h5" "$out/cases/device/$c/output.h5" --rtol 1e-10 \
    > "$out/cases/$c.compare.txt" 2>&1
  rc=$?
  worst=$(awk 'NR > 2 && $1 !~ /^(same|DIFFERENT|differs)/ && NF >= 4 {print $3, $1}' "$out/cases/$c.compare.txt" |
    sort -g | tail -n 1)
  if [ $rc = 0 ]; then say "  $c: same within 1e-10 (largest relative difference ${worst:-0})"
  else fail "$c: $(tail -n 1 "$out/cases/$c.compare.txt") (largest: ${worst:-?}; $out/cases/$c.compare.txt)"; fi
done

# --- 5. throughput and memory ------------------------------------------------------------------------
bench=$cuda_build/bench/spsph-bench
if [ -x "$bench" ]; then
  if [ $stand_in = 1 ]; then
    filter='BM_StandardSphStagePairLoop(Sliced)?/10000/|BM_StandardSphStep(InPlace)?/10000/|BM_StressParticleStepMoving/config:3/nodes:10000/|BM_TwoPhaseStepStandardSph/10000/'
    bench_env=(env OMP_NUM_THREADS=2) min_time=0.01
  else
    filter='BM_StandardSphStagePairLoop(Sliced)?/|BM_StandardSphStep(InPlace)?/|BM_StressParticleStepMoving/config:(1|3)/|BM_TwoPhaseStep'
    filter="($filter)(nodes:)?(100000|1000000|10000000)/"
    bench_env=(env SPSPH_BENCH_LARGE=1) min_time=0.5
  fi
  say "== spsph-bench ($filter)"
  timeout 300 "${bench_env[@]}" "$bench" --benchmark_filter="$filter" --benchmark_min_time=$min_time \
    --benchmark_out="$out/bench.json" --benchmark_out_format=json > "$out/bench.txt" 2>&1 ||
    fail "spsph-bench (log: $out/bench.txt)"
  if command -v python3 > /dev/null && [ -s "$out/bench.json" ]; then
    python3 - "$out/bench.json" <<'EOF' | tee -a "$summary"
import json, sys
runs = json.load(open(sys.argv[1]))["benchmarks"]
print(f"{'benchmark':62s} {'ms/iter':>9s} {'pairs/s':>10s} {'node-steps/s':>13s} {'B/node':>8s}")
for r in runs:
    f = lambda k: f"{r[k]:.3g}" if k in r else "-"
    rate = r.get("node_steps_per_s", r.get("particles_per_s", r.get("node_stages_per_s")))
    print(f"{r['name'][:62]:62s} {r['real_time']:9.3g} {f('pairs_per_s'):>10s} "
          f"{(f'{rate:.3g}' if rate else '-'):>13s} {f('bytes_per_node'):>8s}")
EOF
  else
    tail -n 20 "$out/bench.txt" >> "$summary"
  fi
else
  fail "$bench missing"
fi

say "device-check finished in $(( $(date +%s) - start )) s with $failures failure(s); results in $out"
[ $failures = 0 ]
