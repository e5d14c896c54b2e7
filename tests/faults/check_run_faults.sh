#!/usr/bin/env bash
# Long-run safety of `spsph run`, one scenario per call (each a ctest of its own):
#
#   check_run_faults.sh SPSPH WORKDIR SCENARIO
#
#   restart_CASE     CASE run to N steps vs. run to N/2 with a checkpoint, then --restart to N:
#                    bitwise identical probes, flow, summary and last frame (case_digest.sh)
#   sigint, sigterm  a run stopped by the signal exits 130 / 143 with closed files, summary.json
#                    "status": "interrupted" and a checkpoint; restarted, it ends bitwise identical
#                    to a run that was never stopped
#   diverged         10x the stable dt: exit 3, "status": "diverged", no NaN in probes.csv or frames
#   busy_directory   a second run into the directory of a running one is refused (exit 2)
#   used_directory   a run into a directory holding another run's output is refused without
#                    --overwrite (exit 2, nothing touched) and starts clean with it
#   disk_full        writes fail (ulimit -f): exit 1, a message, no file left looking complete
#   bad_checkpoint   --restart of a missing file, a non-checkpoint, another case's checkpoint: exit 2
#   thread_counts    1 and 2 OpenMP threads give bitwise equal output, kinetic energy included
set -euo pipefail
spsph=$1 work=$2 scenario=$3
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
digest="$here/../golden/case_digest.sh"
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-2} OMP_WAIT_POLICY=passive
rm -rf "$work"
mkdir -p "$work"
cd "$work"

fail() { echo "FAIL: $*" >&2; exit 1; }
expect_rc() {  # expect_rc WANT COMMAND...
  local want=$1 rc=0
  shift
  "$@" > cmd.out 2> cmd.err || rc=$?
  [ "$rc" -eq "$want" ] || { cat cmd.out cmd.err >&2; fail "'$*' exited $rc, expected $want"; }
}
status_of() { grep -o '"status": "[a-z]*"' "$1/summary.json" | cut -d'"' -f4; }
# The digest of a finished output directory (case_digest.sh's, without running).
digest_of() { "$digest" --digest-only "$1" | grep -v '"checkpoint"'; }
no_partials() {
  local left
  left=$(find "$1" -name '*.partial')
  [ -z "$left" ] || fail "files left unfinished: $left"
}

# A collapse case with probes at the foot, inside and on top of the soil (velocity and stress on
# the nodes, plastic strain on the stress-points where there are some) and a frame every 50 steps.
with_probes() {  # CASE -> case.toml
  cat "$here/../../cases/$1.toml" > case.toml
  cat >> case.toml <<'PROBES'

[[probe]]
name = "u_foot"
field = "ux"
point = [3.9, 0.1]

[[probe]]
name = "syy_inside"
field = "syy"
point = [1.0, 0.5]

[[probe]]
name = "disp_top"
field = "disp"
point = [3.0, 1.9]
PROBES
  if grep -q 'stress_particle_sph' case.toml; then
    printf '\n[[probe]]\nname = "eps_p_sp"\nfield = "eps_p"\nset = "stress_points"\npoint = [3.5, 0.5]\n' >> case.toml
  fi
  sed -i 's/^output_interval = .*/output_interval = 0.005/' case.toml
}

restart_case() {  # CASE STEPS
  local steps=$2 half=$(( $2 / 2 ))
  with_probes "$1"
  local case=case.toml
  "$spsph" run "$case" --max-steps "$steps" --out whole --quiet
  "$spsph" run "$case" --max-steps "$half" --checkpoint-every 1e9 --out halves --quiet
  [ -f halves/checkpoint.h5 ] || fail "no checkpoint after the first half"
  "$spsph" run --restart halves/checkpoint.h5 --max-steps "$steps" --quiet
  no_partials halves
  diff <(digest_of whole) <(digest_of halves) > digest.diff || { head -40 digest.diff >&2; fail "$case: restarted run differs"; }
  cmp whole/output.xmf halves/output.xmf || fail "$case: the restarted run's XDMF index differs"
  echo "$1: run to $steps steps and run to $half + restart to $steps agree bitwise" \
    "($(($(wc -l < whole/probes.csv) - 1)) probe rows, $(($(cat whole/flow.csv 2>/dev/null | wc -l) - 1)) flow rows)"
}

wait_for_rows() {  # FILE ROWS: until the (partial) CSV has more than that many lines
  local file=$1 rows=$2
  for _ in $(seq 1 1200); do
    [ -f "$file" ] && [ "$(wc -l < "$file")" -gt "$rows" ] && return 0
    sleep 0.1
  done
  fail "$file never reached $rows rows"
}

interrupted() {  # SIGNAL EXIT_CODE
  local sig=$1 want=$2 case=case.toml steps=3000
  with_probes collapse_cohesive_coarse_sp
  "$spsph" run "$case" --max-steps "$steps" --out stopped > stopped.log 2>&1 &
  local pid=$! rc=0
  wait_for_rows stopped/probes.csv.partial 30
  kill -s "$sig" "$pid"
  wait "$pid" || rc=$?
  [ "$rc" -eq "$want" ] || { cat stopped.log >&2; fail "SIG$sig: exit $rc, expected $want"; }
  no_partials stopped
  for f in output.h5 output.xmf probes.csv summary.json checkpoint.h5; do
    [ -f "stopped/$f" ] || fail "SIG$sig: no $f"
  done
  [ "$(status_of stopped)" = interrupted ] || fail "SIG$sig: summary status is '$(status_of stopped)'"
  local at
  at=$(grep -o '"steps": [0-9]*' stopped/summary.json | grep -o '[0-9]*$')
  [ "$at" -lt "$steps" ] || fail "SIG$sig: the run was not stopped early (step $at)"
  local until=$(( at + 40 ))
  "$spsph" run --restart stopped/checkpoint.h5 --max-steps "$until" --quiet
  "$spsph" run "$case" --max-steps "$until" --out whole --quiet
  diff <(digest_of whole) <(digest_of stopped) > digest.diff || { head -40 digest.diff >&2; fail "SIG$sig: restarted run differs"; }
  cmp whole/output.xmf stopped/output.xmf || fail "SIG$sig: the restarted run's XDMF index differs"
  echo "SIG$sig at step $at: exit $rc, summary interrupted, restart to step $until agrees bitwise with an unstopped run"
}

case "$scenario" in
  restart_standard_sph) restart_case collapse_cohesive_coarse 300 ;;
  restart_inside_sp2) restart_case collapse_noncohesive_coarse_inside 300 ;;
  restart_outside_iib) restart_case collapse_cohesive_coarse_sp 300 ;;
  restart_two_phase)
    restart_case submerged_soil_coarse 300
    # From the settled state, a variant with drag (what a restart may change) runs on; a material
    # change is refused, naming the key.
    "$spsph" run --restart halves/checkpoint.h5 --out with_drag --max-steps 320 --quiet --set coupling.drag=linear \
      --set coupling.terminal_velocity=1 --set coupling.particle_reynolds=100
    [ "$(status_of with_drag)" = completed ] || fail "restart with drag: status '$(status_of with_drag)'"
    expect_rc 2 "$spsph" run --restart halves/checkpoint.h5 --out stiffer --max-steps 320 --quiet \
      --set 'phase[0].material.young_modulus=2e8'
    grep -q -- "--set phase\[0\].material.young_modulus: a restart continues" cmd.err || fail "material change: $(cat cmd.err)"
    # A drag stiffer than RK4 can step is refused before anything runs
    expect_rc 2 "$spsph" run --restart halves/checkpoint.h5 --out stiff --max-steps 320 --quiet \
      --set coupling.drag=linear --set coupling.terminal_velocity=0.05 --set coupling.particle_reynolds=10
    grep -q "coupling.drag: the linear drag relaxes the slip" cmd.err || fail "stiff drag: $(cat cmd.err)"
    echo "restart with --set coupling.drag=linear ran on; a too stiff drag and --set phase[0].material.young_modulus refused"
    ;;
  sigint) interrupted INT 130 ;;
  sigterm) interrupted TERM 143 ;;
  diverged)
    # 10x the stable step of the bundled slope (validate prints dt).
    dt=$("$spsph" validate slope_elastic_std | grep -o 'dt = [0-9.e+-]*' | cut -d' ' -f3)
    big=$(awk -v dt="$dt" 'BEGIN { printf "%.6g", 10 * dt }')
    expect_rc 3 "$spsph" run slope_elastic_std --set time.dt="$big" --set time.force_dt=true --out blown --quiet
    grep -q "diverged at step" cmd.err || fail "no divergence message: $(cat cmd.err)"
    no_partials blown
    [ "$(status_of blown)" = diverged ] || fail "summary status is '$(status_of blown)'"
    ! grep -qi 'nan\|inf' blown/probes.csv || fail "probes.csv holds NaN/inf"
    h5dump -d "$(h5ls -r blown/output.h5 | awk '/position/ {print $1}' | tail -1)" blown/output.h5 > frame.txt
    ! grep -qi 'nan\|inf' frame.txt || fail "the last frame holds NaN/inf"
    echo "10 x dt: $(cat cmd.err)"
    # A blow-up within a step (water with c0 = 1e-9 m/s: positions near 1e308 before the step
    # ends, where the coupling's cell grid refuses them) is a divergence as well, not a failure.
    expect_rc 3 "$spsph" run debris_flow_coarse_a --set 'phase[1].material.sound_speed=1e-9' --max-steps 3 \
      --out blown_within --quiet
    grep -q "the step stopped" cmd.err || fail "no word of the failed step: $(cat cmd.err)"
    no_partials blown_within
    [ "$(status_of blown_within)" = diverged ] || fail "summary status is '$(status_of blown_within)'"
    echo "within a step: $(cat cmd.err)"
    ;;
  busy_directory)
    "$spsph" run slope_viscoplastic_std --out busy --quiet > busy.log 2>&1 &
    pid=$!
    wait_for_rows busy/probes.csv.partial 5
    expect_rc 2 "$spsph" run slope_elastic_std --out busy --overwrite --quiet
    kill -s KILL "$pid"; wait "$pid" 2> /dev/null || true
    grep -q "in use by another spsph run" cmd.err || fail "message: $(cat cmd.err)"
    echo "second run: $(cat cmd.err)"
    ;;
  used_directory)
    "$spsph" run collapse_cohesive_coarse --max-steps 5 --out used --quiet
    before=$(sha256sum used/flow.csv)
    expect_rc 2 "$spsph" run slope_elastic_std --max-steps 5 --out used --quiet
    grep -q -- "--overwrite" cmd.err || fail "message: $(cat cmd.err)"
    [ "$(sha256sum used/flow.csv)" = "$before" ] || fail "the refused run touched the old output"
    expect_rc 0 "$spsph" run slope_elastic_std --max-steps 5 --out used --overwrite --quiet
    [ ! -e used/flow.csv ] || fail "--overwrite left the old case's flow.csv"
    echo "refused: $(head -1 cmd.err 2>/dev/null || true)"
    ;;
  disk_full)
    rc=0
    (ulimit -f 64; "$spsph" run collapse_cohesive_coarse_sp --max-steps 400 --out full --quiet) > full.log 2>&1 || rc=$?
    [ "$rc" -eq 1 ] || { cat full.log >&2; fail "exit $rc, expected 1"; }
    grep -q "^error: " full.log || fail "no error message: $(cat full.log)"
    ! grep -q "terminate called" full.log || fail "uncaught exception"
    no_partials full
    for f in output.h5 output.xmf probes.csv summary.json; do
      [ ! -e "full/$f" ] || fail "$f left looking complete"
    done
    grep -q "File too large" full.log || fail "the message does not say why: $(cat full.log)"
    echo "64 kB file size limit: $(cat full.log)"
    ;;
  bad_checkpoint)
    expect_rc 2 "$spsph" run --restart nowhere/checkpoint.h5 --quiet
    grep -q "does not exist" cmd.err || fail "missing file: $(cat cmd.err)"
    echo "not hdf5" > fake.h5
    expect_rc 2 "$spsph" run --restart fake.h5 --quiet
    grep -q "not an HDF5 file" cmd.err || fail "not HDF5: $(cat cmd.err)"
    "$spsph" run slope_elastic_std --max-steps 4 --checkpoint-every 1e9 --out one --quiet
    expect_rc 2 "$spsph" run --restart one/output.h5 --quiet
    grep -q "not an spsph checkpoint" cmd.err || fail "frames file: $(cat cmd.err)"
    expect_rc 2 "$spsph" run slope_elastic_sp --restart one/checkpoint.h5 --max-steps 8 --out other --quiet
    grep -q "not of this case" cmd.err || fail "other case: $(cat cmd.err)"
    [ ! -e other ] || fail "a refused restart created its output directory"
    expect_rc 2 "$spsph" run --restart one/checkpoint.h5 --max-steps 8 --set method.damping=5 --quiet
    grep -q -- "--set method.damping: a restart continues the stored state" cmd.err || fail "--set on a restart: $(cat cmd.err)"
    expect_rc 2 "$spsph" run --restart one/checkpoint.h5 --max-steps 4 --quiet
    grep -q "give a later --end-time" cmd.err || fail "nothing to do: $(cat cmd.err)"
    echo "refused: missing, not HDF5, not a checkpoint, another case, --set on a restart, nothing left to run"
    ;;
  thread_counts)
    with_probes collapse_cohesive_coarse_sp
    OMP_NUM_THREADS=1 "$spsph" run case.toml --max-steps 200 --out one --quiet
    OMP_NUM_THREADS=2 "$spsph" run case.toml --max-steps 200 --out two --quiet
    diff <(digest_of one) <(digest_of two) > digest.diff || { head -20 digest.diff >&2; fail "1 and 2 threads differ"; }
    echo "1 and 2 threads: bitwise equal (flow.csv kinetic energy $(tail -1 two/flow.csv | cut -d, -f2))"
    ;;
  *) fail "unknown scenario '$scenario'" ;;
esac
