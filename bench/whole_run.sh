#!/usr/bin/env bash
# Whole-run timing of the thesis's cost case (Table 5.4: the cohesive collapse, 5000 nodes, 2.5 s,
# dt = 1.5e-5 s, 166,667 RK4 steps) for each method, against the thesis's serial Fortran hours and
# issue 14's targets (100x the thesis; outside IIB within 2x Standard SPH).
#
#   bench/whole_run.sh [--spsph BIN] [--methods std,sp1,sp2,sp3,iib] [--end-time T] [--out DIR]
#
#   --spsph BIN     the app (default build/openmp/apps/spsph)
#   --methods LIST  which runs (default all five): std = collapse_cohesive (Standard SPH, no XSPH, as
#                   Table 5.4's first column); sp1/sp2/sp3 = the same block and material by
#                   Stress-Particle SPH, inside approach SP1/SP2/SP3 (collapse_noncohesive_inside with
#                   c = 5 kPa: its nodes node-centred, as the inside approach needs; no XSPH); iib = collapse_cohesive_sp (outside IIB,
#                   velocity-vector motion, XSPH 0.5; no thesis time)
#   --end-time T    simulated seconds (default 2.5, the whole run; the issue asks for whole runs, since
#                   the flow phase rebuilds lists more often than the first steps). A shorter run's
#                   thesis time and target are scaled by its step count.
#   --out DIR       where runs and report.txt go (default whole-run-out)
#
# Threads: OMP_NUM_THREADS as set (default 2). Time on a quiet machine: another busy process on a
# 2-core machine slows two OpenMP threads many times over.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
spsph=build/openmp/apps/spsph methods=std,sp1,sp2,sp3,iib end_time=2.5 out=whole-run-out
while [ $# -gt 0 ]; do
  case "$1" in
    --spsph) spsph=$2; shift 2 ;;
    --methods) methods=$2; shift 2 ;;
    --end-time) end_time=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    -h|--help) sed -n '2,20p' "$0"; exit 0 ;;
    *) echo "whole_run.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[ -x "$spsph" ] || { echo "whole_run.sh: $spsph not found: build it first (ci/test.sh)" >&2; exit 2; }
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-2} OMP_PROC_BIND=${OMP_PROC_BIND:-false}
mkdir -p "$out"
report=$out/report.txt
cohesive=(--set material.cohesion=5000.0)  # collapse_noncohesive_inside made cohesive: the same nodes, node-centred

# method | case | overrides | thesis hours (Table 5.4, without XSPH; - where the thesis has none) | target s
run_one() {
  local m=$1 case overrides=() hours target
  case "$m" in
    std) case=collapse_cohesive hours=5.3 target=190 ;;
    sp1) case=collapse_noncohesive_inside hours=10.6 target=380 overrides=("${cohesive[@]}" --set stress_points.configuration=SP1) ;;
    sp2) case=collapse_noncohesive_inside hours=18.3 target=660 overrides=("${cohesive[@]}" --set stress_points.configuration=SP2) ;;
    sp3) case=collapse_noncohesive_inside hours=28.5 target=1030 overrides=("${cohesive[@]}" --set stress_points.configuration=SP3) ;;
    iib) case=collapse_cohesive_sp hours=- target=2xstd ;;
    *) echo "whole_run.sh: unknown method '$m' (expected std, sp1, sp2, sp3 or iib)" >&2; exit 2 ;;
  esac
  echo "== $m: $case ${overrides[*]:-} to t = $end_time s" >&2
  "$spsph" run "$case" "${overrides[@]}" --end-time "$end_time" --out "$out/$m" --overwrite --quiet > "$out/$m.log" 2>&1 ||
    { echo "whole_run.sh: the $m run failed (exit $?, log $out/$m.log)" >&2; tail -n 5 "$out/$m.log" >&2; exit 1; }
  python3 - "$out/$m/summary.json" "$m" "$hours" "$target" << 'EOF'
import json, sys
s = json.load(open(sys.argv[1]))
m, hours, target = sys.argv[2], sys.argv[3], sys.argv[4]
steps, wall = s["steps"], s["wall_seconds"]
pts = s.get("n_stress_points", 0)
thesis = "-" if hours == "-" else "%.1f" % (float(hours) * 3600 * steps / 166667)
if target != "2xstd":  # a shorter run is held to the same rate
    target = "%.3g" % (float(target) * steps / 166667)
print(m, s["n_nodes"], pts, steps, "%.3f" % wall, "%.3g" % s["node_steps_per_s"], thesis, target, s["status"])
EOF
}

{
  echo "# bench/whole_run.sh, $(date -u +%F), $("$spsph" info 2>&1 | grep -i 'backend' | head -n 1 | sed 's/^ *//'), OMP_NUM_THREADS=$OMP_NUM_THREADS, end time $end_time s"
  echo "method nodes stress_points steps wall_s node_steps_per_s thesis_s target_s status"
} > "$report.tmp"
for m in $(tr ',' ' ' <<< "$methods"); do run_one "$m" >> "$report.tmp"; done
python3 - "$report.tmp" << 'EOF' > "$report"
import sys
lines = open(sys.argv[1]).read().splitlines()
print(lines[0])
rows = [l.split() for l in lines[2:]]
std = next((r for r in rows if r[0] == "std"), None)
print("%-6s %7s %7s %8s %9s %14s %10s %9s %9s %9s" % ("method", "nodes", "points", "steps", "wall_s",
      "node_steps/s", "thesis_s", "x_thesis", "x_std", "target_s"))
for r in rows:
    wall = float(r[4])
    x_thesis = "-" if r[6] == "-" else "%.0f" % (float(r[6]) / wall)
    x_std = "-" if std is None else "%.2f" % (wall / float(std[4]))
    target = r[7]
    if target == "2xstd":
        target = "-" if std is None else "%.3g" % (2 * float(std[4]))
    print("%-6s %7s %7s %8s %9s %14s %10s %9s %9s %9s%s" % (r[0], r[1], r[2], r[3], r[4], r[5], r[6],
          x_thesis, x_std, target, "" if r[8] == "completed" else "  (" + r[8] + ")"))
EOF
rm -f "$report.tmp"
cat "$report"
