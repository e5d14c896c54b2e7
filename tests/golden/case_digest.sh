#!/usr/bin/env bash
# Runs one bundled case for a fixed number of steps and prints a digest of its output: probes.csv
# and flow.csv verbatim (17 significant digits: round-trip exact), the summary metrics and series
# (without the wall-clock ones), and the SHA-256 of every dataset of the last HDF5 frame as raw
# little-endian binary. Two runs print the same digest only if their results are bitwise equal.
#
#   case_digest.sh SPSPH OUT_DIR CASE STEPS [--set key=value]...
#   case_digest.sh --digest-only OUT_DIR      the digest of an existing run's output
set -euo pipefail
if [ "$1" = --digest-only ]; then
  out=$2
else
  spsph=$1 out=$2 case=$3 steps=$4
  shift 4
  rm -rf "$out"
  "$spsph" run "$case" --max-steps "$steps" --out "$out" --quiet "$@" > "$out.log" 2>&1 ||
    { cat "$out.log" >&2; exit 1; }
  echo "# $case, $steps steps $*"
fi
for f in probes.csv $(cd "$out" && ls flow.csv flow_*.csv 2> /dev/null); do  # flow_<phase>.csv: multi-phase
  [ -f "$out/$f" ] && { echo "== $f"; cat "$out/$f"; }
done
echo "== summary.json"
grep -v -E '"(wall_seconds|node_steps_per_s|threads|backend|source)"' "$out/summary.json"
last=$(h5ls "$out/output.h5/frames" | awk '{print $1}' | sort | tail -1)
echo "== last frame $last"
for set in $(h5ls "$out/output.h5/frames/$last" | awk '{print $1}'); do
  for field in $(h5ls "$out/output.h5/frames/$last/$set" | awk '{print $1}'); do
    h5dump -d "/frames/$last/$set/$field" -b LE -o "$out.dataset.bin" "$out/output.h5" > /dev/null
    echo "$set/$field $(sha256sum < "$out.dataset.bin" | cut -c1-64)"
  done
done
rm -f "$out.dataset.bin"
