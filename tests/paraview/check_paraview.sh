#!/usr/bin/env bash
# Opens spsph's output.xmf in ParaView (pvpython, under xvfb-run) for a 1D run (one set, X_Y_Z
# geometry) and a 2D Stress-Particle run with walls (nodes, stress_points, dummy_nodes), and checks
# it against output.h5 with check_xdmf.py. Exit 77 (ctest: skipped) where ParaView, xvfb-run or
# pvpython's h5py is missing: `ci/bootstrap.sh --with-paraview` installs them.
#
#   check_paraview.sh SPSPH WORK_DIR
set -euo pipefail
spsph=$1 work=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
for tool in pvpython xvfb-run; do
  command -v "$tool" > /dev/null || { echo "skipped: $tool not found (ci/bootstrap.sh --with-paraview)"; exit 77; }
done
rm -rf "$work"
mkdir -p "$work"
export OMP_PROC_BIND=false OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
"$spsph" run --out "$work/bar" --max-steps 200 --quiet
"$spsph" run collapse_cohesive_coarse_sp --out "$work/collapse_sp" --max-steps 60 --set time.output_interval=0.002 \
  --quiet
status=0
for run in bar collapse_sp; do
  echo "== $run"
  # -a: a free display number, so parallel ctest runs do not collide.
  xvfb-run -a pvpython --force-offscreen-rendering "$here/check_xdmf.py" "$work/$run" || status=$?
  [ "$status" = 77 ] && exit 77
  [ "$status" = 0 ] || { echo "ParaView check of $run failed (exit $status)"; exit 1; }
done
