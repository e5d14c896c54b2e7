#!/usr/bin/env bash
# The golden regression runs of golden_runs.txt: each run's digest (case_digest.sh) must equal
# tests/data/golden/<id>.digest byte for byte, i.e. the results must be bitwise those recorded.
# The digests were recorded from the code before the phase redesign (issue 11) and re-recorded for
# issue 12, where only two things changed: summary.json gained "status", and the kinetic energy in
# flow.csv became a deterministic block sum (kernels/DeterministicSum.hpp; it moved by at most 2e-14
# relative, every other value of every run bitwise as before). Re-recorded for issue 14: the
# Standard SPH stage loop sums m_j (sigma_i / rho_i^2 + sigma_j / rho_j^2) on packed per-node rows
# (kernels/StandardSphSources.hpp) instead of m_j / rho_i^2 sigma_i + m_j / rho_j^2 sigma_j per pair,
# and the artificial stress takes f^n by squaring in the same pass: the 10 Standard SPH runs moved by round-off
# (collapse_cohesive after 1000 steps: stress 3.9e-16, velocity 3.8e-16 relative), the 22
# Stress-Particle and water runs stayed bitwise. Re-recorded when summary.json gained the metric
# "neighbour_list_builds" (the only line added; every other line bitwise as before, also with the
# one-pass refresh of both transfer lists, TransposedPairs.hpp). Re-recorded when the stress-point
# -> node list became the transpose of the node -> stress-point list (rows in ascending node index
# instead of the cell grid's order; Stress-Particle runs only): the 17 cohesive, elastic and water
# runs stay within 1e-9 of the largest value per dataset (`spsph compare --rtol 1e-9`); the 9
# non-cohesive (c = 0) Stress-Particle runs move more, as round-off decides which points yield (after
# 300 steps up to 1.3e-6 relative in stress, 7e-2 in plastic strain). Re-recorded for the water's
# density diffusion, whose hydrostatic correction became a series instead of pow(1 + x, 1/gamma) - 1
# (core/materials/TaitHydrostaticDensity.hpp; more accurate, the pow cancelled): the 4 runs with
# diffusion moved by round-off (`spsph compare` against the old build: water pressure 3.7e-10 of its
# largest value, water velocity 3e-10; in the three debris flows the c = 0 soil then amplifies it as
# above, stress up to 1.8e-5, plastic strain 2.4e-2; submerged_soil_coarse within 2.1e-12), the 28
# others stayed bitwise. Re-recorded when Tait's p_w = B ((rho/rho_w0)^gamma - 1) took the integer
# gamma by squaring in rho/rho_w0 - 1 (TaitWater.hpp; no pow, no cancellation): the 5 water runs
# moved by round-off against the build before (water_column_coarse: pressure 1.3e-13, velocity
# 3.7e-14 of their largest values; submerged_soil_coarse 2.1e-12; the debris flows as above), the
# 27 others bitwise. OMP_NUM_THREADS stays pinned.
#
#   check_golden.sh SPSPH WORK_DIR [ID]            check all runs (or one)
#   check_golden.sh --record SPSPH WORK_DIR [ID]   (re)write the digests: only for an intended change
set -euo pipefail
record=0
if [ "${1:-}" = "--record" ]; then record=1; shift; fi
spsph=$(realpath "$1") work=$2 only=${3:-}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
golden=$here/../data/golden
mkdir -p "$work" "$golden"
export OMP_NUM_THREADS=2 OMP_PROC_BIND=false OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
failed=0 checked=0
while IFS='|' read -r id case steps overrides; do
  id=$(echo "$id" | xargs) case=$(echo "$case" | xargs) steps=$(echo "$steps" | xargs)
  [ -z "$id" ] || [ "${id:0:1}" = "#" ] && continue
  [ -n "$only" ] && [ "$id" != "$only" ] && continue
  sets=()
  for o in $overrides; do sets+=(--set "$o"); done
  digest=$("$here/case_digest.sh" "$spsph" "$work/$id" "$case" "$steps" "${sets[@]}")
  checked=$((checked + 1))
  if [ $record = 1 ]; then
    printf '%s\n' "$digest" > "$golden/$id.digest"
    echo "recorded $id"
  elif ! diff <(printf '%s\n' "$digest") "$golden/$id.digest" > "$work/$id.diff"; then
    echo "DIFFERS: $id (diff in $work/$id.diff)"; head -20 "$work/$id.diff"
    failed=$((failed + 1))
  else
    echo "bitwise equal: $id"
  fi
done < "$here/golden_runs.txt"
[ $checked -gt 0 ] || { echo "no run matched '$only'"; exit 1; }
echo "$checked runs, $failed differ"
[ $failed = 0 ]
