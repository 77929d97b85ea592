#!/usr/bin/env bash
# A simulated match as real processes: field_sim (both teams), the arbiter, omni-refbox --auto,
# two referee_bridges and 2 x N robot stacks, in lockstep; progress on stderr, then one JSON line
# with the result on stdout (score, shots, possession, violations, cycle times, sim speed).
#   deploy/match.sh [--size 1v0|1v1|3v3|5v5] [--minutes M] [--seed S] [--realtime] [omni-match ARGS]
# Defaults: --size 3v3 --minutes 2 --seed 1. Logs: build/match-logs/<process>.log.
# More options (--set KEY=VALUE for the robots, --field-set, --arbiter-set, --offset): see
# build/bin/omni-match --help.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

omni_help_if_asked 2 8 "$@"
omni_setup >&2
mapfile -t robot_processes < <(grep -E '^[a-z_]+$' "$OMNI_ROOT/deploy/robot_processes")
omni_build omni-match field_sim arbiter omni-refbox referee_bridge "${robot_processes[@]}" >&2
exec "$OMNI_BUILD/bin/omni-match" --json --log-dir "$OMNI_BUILD/match-logs" "$@"
