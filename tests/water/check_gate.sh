#!/bin/sh
# A lock gate (wall.remove_at): the coarse water column behind a gate at x = 1 m, removed at
# t = 0.3 s. Before, the front must stay behind the gate (front_x + dx/2 <= 1.0 m + dx/4); after,
# the column must surge: at t = 0.6 s, 0.3 s after the release, front_x > 1.5 m (Martin & Moyce:
# Z ~ 1.7 at T = 1.3). Then a restart from a checkpoint after the removal (t = 0.4 s) must end
# bitwise as the unbroken run (tests/golden/case_digest.sh), the gate staying removed.
# usage: check_gate.sh SPSPH CASE OUT
set -eu
spsph=$1 case=$2 out=$3
rm -rf "$out"
OMP_WAIT_POLICY=passive "$spsph" run "$case" --out "$out" > "$out.log" 2>&1 || { cat "$out.log"; exit 1; }
grep -q "^time,kinetic_energy,front_x" "$out/flow.csv" || { echo "flow.csv lacks front_x"; exit 1; }
awk -F, 'NR > 1 {
  t = $1; x = $3 + 0.02
  if (t < 0.3 - 1e-9 && x > 1.01) { printf "front at %.3f m at t = %.3f s, before the gate opened\n", x, t; bad = 1 }
  last_t = t; last_x = x
  if (t < 0.3 - 1e-9) held = x
}
END {
  printf "behind the gate until 0.3 s (front %.3f m); at t = %.3f s the front is at %.3f m\n", held, last_t, last_x
  if (last_t < 0.6 - 1e-6 || last_x <= 1.5) { print "FAIL: the column did not surge after the gate opened"; exit 1 }
  if (bad) { print "FAIL"; exit 1 }
  print "PASS"
}' "$out/flow.csv"

digest="$(dirname "$0")/../golden/case_digest.sh"
rm -rf "$out.halves"
"$spsph" run "$case" --out "$out.halves" --max-steps 2500 --checkpoint-every 1e9 --quiet
"$spsph" run --restart "$out.halves/checkpoint.h5" --quiet
"$digest" --digest-only "$out" | grep -v '"checkpoint"' > "$out.whole.digest"
"$digest" --digest-only "$out.halves" | grep -v '"checkpoint"' > "$out.halves.digest"
cmp -s "$out.whole.digest" "$out.halves.digest" || { diff "$out.whole.digest" "$out.halves.digest" | head -20; echo "FAIL: the restart after the gate's removal differs"; exit 1; }
echo "restart at t = 0.4 s (after the removal): bitwise equal to the unbroken run"
