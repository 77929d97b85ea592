#!/usr/bin/env bash
# field_sim plus K robot stacks of team 0 in lockstep on this machine; Ctrl-C stops everything.
#   deploy/sim.sh [--robots K] [--field msl|lab] [--seed N] [-- ARGS for every robot process]
set -uo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

robots=1; field=msl; seed=1; extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --robots) robots=$2; shift 2 ;;
    --field) field=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    -h|--help) omni_usage 2 3; exit 0 ;;
    --) shift; extra=("$@"); break ;;
    *) echo "sim.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
omni_setup >&2
omni_build >&2
ids=$(seq -s, 1 "$robots")
# Robot i starts at x = -i m on the centre line facing +x; the environment models start there too.
pose() { echo "-$1,0,0"; }
poses=$(for i in $(seq 1 "$robots"); do pose "$i"; done | paste -sd,)
log_dir="$OMNI_BUILD/sim-logs"; mkdir -p "$log_dir"
"$OMNI_BUILD/bin/field_sim" --set time.mode=lockstep --set "field_sim.field=$field" \
  --set "field_sim.seed=$seed" --set "field_sim.team0_robots=[$ids]" --set "field_sim.start_poses=[$poses]" 2>>"$log_dir/field_sim.log" &
pids=($!)
for i in $(seq 1 "$robots"); do
  bash "$OMNI_ROOT/deploy/robot.sh" --team 0 --id "$i" --sim --log-dir "$log_dir/robot$i" \
    -- --set time.mode=lockstep --set "environment_model.start_pose=[$(pose "$i")]" "${extra[@]}" &
  pids+=($!)
done
trap 'kill -TERM "${pids[@]}" 2>/dev/null; wait; exit 0' INT TERM
echo "sim.sh: field_sim and $robots robot stack(s) running; logs in $log_dir; Ctrl-C stops" >&2
wait
