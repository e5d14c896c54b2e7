#!/usr/bin/env bash
# tools/plot_run.py on short runs: a 2D collapse with walls and probes (probes, kinetic energy,
# front and height, fracture indicators, free surface) and the 1D default bar (probes, profiles,
# into --out); each PNG checked by check_pngs.py. A directory that is no run output, and one with
# only .partial files, exit 2 naming the problem. Exit 77 (ctest: skipped) where PYTHON lacks
# matplotlib, h5py or numpy (Debian: python3-matplotlib python3-h5py python3-numpy).
#
#   check_plot_run.sh PYTHON SPSPH SOURCE_DIR WORK_DIR
set -euo pipefail
python=$1 spsph=$2 source=$3 work=$4
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
plot=$source/tools/plot_run.py
"$python" -c 'import matplotlib, h5py, numpy' 2> /dev/null ||
  { echo "skipped: $python cannot import matplotlib, h5py and numpy"; exit 77; }
rm -rf "$work"
mkdir -p "$work"
export OMP_PROC_BIND=false OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}

# The coarse cohesive collapse with probes added (the bundled collapses have none).
case_file=$work/collapse_with_probes.toml
cat "$source/cases/collapse_cohesive_coarse.toml" - > "$case_file" <<'PROBES'

[[probe]]
name = "toe_ux"
field = "ux"
point = [3.96, 0.04]

[[probe]]
name = "base_syy"
field = "syy"
point = [1.0, 0.04]

[[probe]]
name = "crest_disp"
field = "disp"
point = [3.96, 1.96]
PROBES
"$spsph" run "$case_file" --out "$work/collapse" --max-steps 400 --set time.output_interval=0.005 --quiet
"$python" "$plot" "$work/collapse" > "$work/collapse.list"
pngs=()
for name in probes kinetic_energy front_and_height fracture free_surface; do
  grep -qx "$work/collapse/plots/$name.png" "$work/collapse.list" || { echo "plot_run.py did not list $name.png"; exit 1; }
  pngs+=("$work/collapse/plots/$name.png")
done
"$python" "$here/check_pngs.py" "${pngs[@]}"

# 1D: no flow metrics, the bar's profiles instead of the free surface; --out elsewhere.
"$spsph" run --out "$work/bar" --max-steps 200 --quiet
"$python" "$plot" "$work/bar" --out "$work/bar_plots" > "$work/bar.list"
[ "$(sort "$work/bar.list")" = "$(printf '%s\n' "$work/bar_plots/probes.png" "$work/bar_plots/profiles.png")" ] ||
  { echo "plot_run.py on the 1D bar wrote:"; cat "$work/bar.list"; exit 1; }
"$python" "$here/check_pngs.py" "$work/bar_plots/probes.png" "$work/bar_plots/profiles.png"

# Not a run output: exit 2, a message naming the problem, nothing drawn.
expect_refusal() {  # DIR MESSAGE
  local rc=0
  "$python" "$plot" "$1" > "$work/refusal.out" 2> "$work/refusal.err" || rc=$?
  [ "$rc" = 2 ] && grep -q "$2" "$work/refusal.err" && [ ! -e "$1/plots" ] ||
    { echo "plot_run.py $1: exit $rc, expected 2 with '$2':"; cat "$work/refusal.err"; exit 1; }
  echo "refused $1: $(cat "$work/refusal.err")"
}
mkdir -p "$work/empty" "$work/unfinished"
touch "$work/unfinished/output.h5.partial"
expect_refusal "$work/empty" "is not an spsph run output"
expect_refusal "$work/unfinished" "the run has not finished"
expect_refusal "$work/no_such_dir" "is not a directory"
echo "plot_run.py: all checks passed"
