#!/usr/bin/env bash
# ci/device-check.sh without a GPU: it must say so and exit 77 having run nothing; with --stand-in
# (the OpenMP build in the CUDA build's place) its whole logic runs: unit-test binaries, two cases
# on both builds compared by spsph compare (1 against 2 threads: bitwise equal), the benchmarks'
# table. On a machine with a GPU this test is skipped (run ci/device-check.sh itself there).
# Usage: check_device_check.sh SOURCE_DIR BUILD_DIR OUT
set -u
src=$1 build=$2 out=$3
if [ "$(nvidia-smi -L 2> /dev/null | grep -c '^GPU ')" -gt 0 ]; then echo "a GPU is here: skipped"; exit 77; fi
rm -rf "$out"
log=$("$src/ci/device-check.sh" --out "$out/no_gpu" --cuda-build "$build" --openmp-build "$build" 2>&1)
rc=$?
echo "$log"
[ $rc = 77 ] || { echo "FAIL: without a GPU device-check.sh exited $rc, expected 77"; exit 1; }
grep -q "no NVIDIA GPU found" <<< "$log" || { echo "FAIL: it did not say that no GPU was found"; exit 1; }
[ ! -d "$out/no_gpu/cases" ] || { echo "FAIL: it ran cases without a GPU"; exit 1; }

"$src/ci/device-check.sh" --stand-in --out "$out/stand_in" --steps 3 --cases slope_elastic_std,water_column_coarse \
  --cuda-build "$build" --openmp-build "$build" || { echo "FAIL: the stand-in run failed"; exit 1; }
summary=$out/stand_in/summary.txt
for c in slope_elastic_std water_column_coarse; do
  grep -q "  $c: same within 1e-10" "$summary" || { echo "FAIL: no verdict 'same' for $c in $summary"; exit 1; }
done
grep -q "passed" "$summary" || { echo "FAIL: no unit-test binary reported"; exit 1; }
grep -q "BM_StandardSphStep/10000" "$summary" || { echo "FAIL: no benchmark table in $summary"; exit 1; }
echo "device-check.sh: detects the missing GPU; its stand-in run compares, tests and benchmarks"
