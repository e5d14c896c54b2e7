#!/usr/bin/env bash
# Side by side with PySPH: the colliding elastic rings (Gray, Monaghan and Swift 2001), PySPH's own
# example pysph.examples.solid_mech.rings (Debian python3-pysph, PySPH 1.0b1: ElasticSolidsScheme,
# Gray-Monaghan solid with artificial stress, XSPH, EPEC stepping) and spsph's counterpart
# bench/cases/rings_pysph.toml (Standard SPH, the same particles, material, kernel, h, AV, artificial
# stress and XSPH; RK4 stepping), both with OpenMP on the same machine in one run.
#
#   bench/pysph_rings.sh [--spsph BIN] [--steps N] [--repeat K] [--out DIR]
#
#   --spsph BIN   the app (default build/openmp/apps/spsph)
#   --steps N     steps of each code (default 200; the rings touch after about 420 steps)
#   --repeat K    timed runs of each code, the fastest kept (default 2)
#   --out DIR     logs and report.txt (default pysph-rings-out)
#
# Reports particle-steps/s of each (PySPH: "Run took" of its solver loop; spsph: wall_seconds of
# its stepping loop; neither counts set-up or PySPH's one-time compilation, done by a warm-up run)
# and the ratio per step and per force evaluation (PySPH's EPEC evaluates the forces twice a step,
# RK4 four times). Threads: OMP_NUM_THREADS (default 2). Time on a quiet machine.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
spsph=build/openmp/apps/spsph steps=200 repeat=2 out=pysph-rings-out
while [ $# -gt 0 ]; do
  case "$1" in
    --spsph) spsph=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --repeat) repeat=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    -h|--help) sed -n '2,19p' "$0"; exit 0 ;;
    *) echo "pysph_rings.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ "$steps" =~ ^[1-9][0-9]*$ ]] || { echo "pysph_rings.sh: --steps must be a positive integer, got '$steps'" >&2; exit 2; }
[[ "$repeat" =~ ^[1-9][0-9]*$ ]] || { echo "pysph_rings.sh: --repeat must be a positive integer, got '$repeat'" >&2; exit 2; }
[ -x "$spsph" ] || { echo "pysph_rings.sh: $spsph not found: build it first (ci/test.sh)" >&2; exit 2; }
# Debian's PySPH lives in the system Python, which a pyenv or venv python3 on PATH may not see.
python=/usr/bin/python3
"$python" -c 'import pysph' 2> /dev/null ||
  { echo "pysph_rings.sh: PySPH not importable by $python: apt-get install python3-pysph" >&2; exit 2; }
rings=$("$python" -c 'import pysph.examples.solid_mech.rings as r; print(r.__file__)')
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-2} OMP_PROC_BIND=${OMP_PROC_BIND:-false}
mkdir -p "$out"

pysph_run() {  # $1 steps, $2 log; prints the particles and the seconds of PySPH's solver loop
  "$python" "$rings" --openmp --max-steps "$1" --disable-output --pfreq 1000000 -d "$out/pysph_output" > "$2" 2>&1 ||
    { echo "pysph_rings.sh: PySPH failed (log $2)" >&2; tail -n 5 "$2" >&2; exit 1; }
  "$python" - "$2" << 'PY'
import re, sys
text = open(sys.argv[1]).read()
n = re.search(r"with (\d+) particles", text)
t = re.search(r"Run took: ([0-9.eE+-]+) secs", text)
if not (n and t):
    sys.exit("pysph_rings.sh: no particle count or 'Run took' in " + sys.argv[1])
print(n.group(1), t.group(1))
PY
}

echo "== PySPH warm-up (compiles the generated code once; cached under ~/.pysph)" >&2
pysph_run 1 "$out/pysph_warmup.log" > /dev/null
best_pysph= best_spsph= n_pysph= n_spsph=
for k in $(seq "$repeat"); do
  echo "== run $k/$repeat: PySPH, $steps steps" >&2
  read -r n_pysph t < <(pysph_run "$steps" "$out/pysph_$k.log")
  best_pysph=$("$python" -c "import sys; a, b = sys.argv[1:]; print(b if not a or float(b) < float(a) else a)" "$best_pysph" "$t")
  echo "== run $k/$repeat: spsph, $steps steps" >&2
  "$spsph" run bench/cases/rings_pysph.toml --max-steps "$steps" --out "$out/spsph_$k" --overwrite --quiet \
    > "$out/spsph_$k.log" 2>&1 || { echo "pysph_rings.sh: spsph failed (log $out/spsph_$k.log)" >&2; exit 1; }
  read -r n_spsph t < <("$python" -c "import json, sys; s = json.load(open(sys.argv[1])); print(s['n_nodes'], s['wall_seconds'])" "$out/spsph_$k/summary.json")
  best_spsph=$("$python" -c "import sys; a, b = sys.argv[1:]; print(b if not a or float(b) < float(a) else a)" "$best_spsph" "$t")
done

"$python" - "$steps" "$n_pysph" "$best_pysph" "$n_spsph" "$best_spsph" "$OMP_NUM_THREADS" << 'PY' | tee "$out/report.txt"
import sys
steps = int(sys.argv[1]); n_p, t_p, n_s, t_s = int(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4]), float(sys.argv[5])
rate_p, rate_s = n_p * steps / t_p, n_s * steps / t_s
print("colliding elastic rings, %d steps, %s OpenMP threads (fastest of the runs)" % (steps, sys.argv[6]))
print("%-7s %9s %9s %22s %16s" % ("code", "particles", "wall [s]", "particle-steps/s", "evaluations/step"))
print("%-7s %9d %9.3f %22.3e %16d" % ("PySPH", n_p, t_p, rate_p, 2))
print("%-7s %9d %9.3f %22.3e %16d" % ("spsph", n_s, t_s, rate_s, 4))
print("spsph / PySPH: %.2fx per step, %.2fx per force evaluation (issue 14's target: 5x per step)"
      % (rate_s / rate_p, 2 * rate_s / rate_p))
PY
