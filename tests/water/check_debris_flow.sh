#!/usr/bin/env bash
# The coarse debris flow (cases/debris_flow_coarse_*.toml, thesis Section 8.5.3) run the thesis's
# way: the reservoir settles behind the gate for 2 s, then each variant continues from the settled
# checkpoint. Usage: check_debris_flow.sh SPSPH CASES_DIR OUT [std|sp]
#   std: variant (a) from t = 0; variant (b) settled once to 2 s, then restarted twice from its
#        checkpoint, with the quadratic drag of its case and with --set coupling.drag=linear;
#        check_debris_flow.py on each, (b) against (a): the drag keeps the fronts together; and
#        (b) unbroken, bitwise equal to (b) restarted.
#   sp:  the same with the Stress-Particle SPH soil (outside IIB), (b) with its case's quadratic drag
#        only: (a) from t = 0, (b) settled and restarted, (b) against (a). (b)'s phi_s evolves on the
#        nodes and each stress-point carries its node's.
# One OpenMP thread: at these sizes (under 1000 particles) a second thread only waits.
set -eu
spsph=$1 cases=$2 out=$3 which=${4:-std}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
python=/usr/bin/python3
[ -x "$python" ] || python=python3
"$python" -c "import h5py, numpy" 2>/dev/null || { echo "skipped: python3 with h5py and numpy needed"; exit 77; }
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive
# The geometry of the coarse cases (their header comments).
geometry=(--dx 0.01 --h 0.012 --gravity 5.0525 -8.4089 --gate-x 0.24 --gate-time 2.0 --bed-end 2.15
  --surface 0 0.0395 --window 1.317 1.367 --tolerance 0.02 --soil-block 24 15 0 0 0.24 0.14422)
rm -rf "$out"
mkdir -p "$out"
run() {  # run NAME ARGS...: one spsph run, its log kept
  local name=$1
  shift
  "$spsph" run "$@" --out "$out/$name" > "$out/$name.log" 2>&1 || { cat "$out/$name.log"; exit 1; }
  tail -n 2 "$out/$name.log"
}
suffix=
[ "$which" = sp ] && suffix=_sp
run a "$cases/debris_flow_coarse_a$suffix.toml"
"$python" "$here/check_debris_flow.py" "$out/a" "${geometry[@]}"
run b_settled "$cases/debris_flow_coarse_b$suffix.toml" --end-time 2.0
run b --restart "$out/b_settled/checkpoint.h5"
variants="b b_linear"
[ "$which" = sp ] && variants=b  # the linear law's restart is the Standard SPH soil's check
[ "$which" = sp ] || run b_linear --restart "$out/b_settled/checkpoint.h5" --set coupling.drag=linear
for b in $variants; do
  echo "== $b"
  "$python" "$here/check_debris_flow.py" "$out/$b" "${geometry[@]}" --compare "$out/a" --closer-than-compared
done
[ "$which" = sp ] && exit 0  # the bitwise restart is checked once, on the Standard SPH soil
# The restart is exact: (b) unbroken ends bitwise equal to (b) restarted from its settled state.
run b_whole "$cases/debris_flow_coarse_b.toml"
digest="$here/../golden/case_digest.sh"
"$digest" --digest-only "$out/b_whole" | grep -v '"checkpoint"' > "$out/b_whole.digest"
"$digest" --digest-only "$out/b" | grep -v '"checkpoint"' > "$out/b.digest"
cmp -s "$out/b_whole.digest" "$out/b.digest" || {
  diff "$out/b_whole.digest" "$out/b.digest" | head -20
  echo "FAIL: variant (b) restarted from the settled checkpoint differs from the unbroken run"
  exit 1
}
echo "variant (b) restarted at t = 2 s: bitwise equal to the unbroken run (flow, probes, summary, last frame)"
