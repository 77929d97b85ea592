#!/usr/bin/env bash
# Starts one robot's six processes (separate PIDs), restarts a crashed one with a log line, and
# stops them all on Ctrl-C / SIGTERM.
#   deploy/robot.sh --team T --id N [--sim] [--config FILE] [--log-dir DIR] [-- ARGS for every process]
# --sim: robot_server and image_server use the simulator's emulated board and camera
# (field_sim must run on the same DDS domain offset, OMNI_DOMAIN_OFFSET).
set -uo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

usage() { omni_usage 2 6; }
team=0; id=1; sim=0; config="$OMNI_ROOT/deploy/config/robot.yaml"; log_dir=""; extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --team) team=$2; shift 2 ;;
    --id) id=$2; shift 2 ;;
    --sim) sim=1; shift ;;
    --config) config=$2; shift 2 ;;
    --log-dir) log_dir=$2; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    --) shift; extra=("$@"); break ;;
    *) echo "robot.sh: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
  esac
done
[ -f "$config" ] || { echo "robot.sh: config file '$config' not found" >&2; exit 2; }
bin="$OMNI_BUILD/bin"
mapfile -t processes < <(grep -E '^[a-z_]+$' "$OMNI_ROOT/deploy/robot_processes")  # the one list
for p in "${processes[@]}"; do
  [ -x "$bin/$p" ] || { echo "robot.sh: $bin/$p is not built (run deploy/test.sh or cmake --build build)" >&2; exit 2; }
done
[ -n "$log_dir" ] && mkdir -p "$log_dir"

declare -A pid_of name_of restarts
start() {
  local p=$1 args=(--config "$config" --team "$team" --robot "$id")
  if [ "$sim" = 1 ] && { [ "$p" = robot_server ] || [ "$p" = image_server ]; }; then args+=(--sim); fi
  if [ -n "$log_dir" ]; then
    "$bin/$p" "${args[@]}" "${extra[@]}" 2>>"$log_dir/$p.log" &
  else
    "$bin/$p" "${args[@]}" "${extra[@]}" &
  fi
  pid_of[$p]=$!; name_of[$!]=$p
}

stopping=0
stop_all() {
  stopping=1
  for p in "${processes[@]}"; do kill -TERM "${pid_of[$p]}" 2>/dev/null; done
  wait
  exit 0
}
trap stop_all INT TERM

for p in "${processes[@]}"; do start "$p"; done
while true; do
  wait -n -p done_pid; status=$?
  [ "$stopping" = 1 ] && break
  [ -n "${done_pid:-}" ] || continue
  p=${name_of[$done_pid]:-}
  [ -n "$p" ] || continue
  unset "name_of[$done_pid]"
  restarts[$p]=$(( ${restarts[$p]:-0} + 1 ))
  echo "robot.sh: team $team robot $id: $p (pid $done_pid) exited with status $status; restarting (restart ${restarts[$p]})" >&2
  sleep 1
  start "$p"
done
