#!/usr/bin/env bash
# The main job. Today: field_sim and one robot stack (all seven processes, the motor board
# emulated on a pty) follow the eight path of thesis ch. 4.4 in lockstep for 60 s of simulated
# time; prints one JSON line of metrics computed from the simulator's ground truth.
# Extra arguments go to `omni-experiment path-following` (see its --help), e.g. --controller vv.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

omni_setup >&2
omni_build omni-experiment field_sim robot_server image_server image_processor \
  environment_model tactics comm_server >&2
exec "$OMNI_BUILD/bin/omni-experiment" path-following --seconds 60 --json \
  --log-dir "$OMNI_BUILD/run-logs" "$@"
