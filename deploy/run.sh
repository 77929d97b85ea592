#!/usr/bin/env bash
# The main job. For now: the closed-loop demo of common/core (one robot following the eight
# path at 1 m/s with the kinematic model, actuator dynamics and wheel saturation); it prints one
# JSON line of metrics. Extra arguments go to omni-sim-demo (see `build/bin/omni-sim-demo --help`).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

omni_setup >&2
omni_build omni-sim-demo >&2
exec "$OMNI_BUILD/bin/omni-sim-demo" "$@"
