#!/bin/sh
# Runs a case, then a Python check on its output directory (ctest water.*).
# usage: run_case_check.sh SPSPH CASE OUT CHECK [CHECK ARGS...]
# Exit 77 (skipped) without Debian's python3 with h5py and numpy (ci/bootstrap.sh installs them).
set -eu
spsph=$1 case=$2 out=$3 check=$4
shift 4
python=/usr/bin/python3
[ -x "$python" ] || python=python3
"$python" -c "import h5py, numpy" 2>/dev/null || { echo "skipped: python3 with h5py and numpy needed"; exit 77; }
rm -rf "$out"
OMP_WAIT_POLICY=passive "$spsph" run "$case" --out "$out" >"$out.log" 2>&1 || { cat "$out.log"; exit 1; }
tail -n 2 "$out.log"
exec "$python" "$check" "$out" "$@"
