#!/usr/bin/env bash
# The main job: a simulated 3 v 3 match of 2 simulated minutes as real processes (field_sim, the
# arbiter, omni-refbox, two referee_bridges, 2 x 3 robot stacks of six processes each, in
# lockstep); progress on stderr, then one JSON line with the result (deploy/match.sh, README
# "Matches"). Extra arguments go to deploy/match.sh, e.g. --seed 2 or --minutes 4.
# The path-following experiment that run.sh ran before: build/bin/omni-experiment path-following.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

omni_help_if_asked 2 6 "$@"
exec bash "$OMNI_ROOT/deploy/match.sh" --size 3v3 --minutes 2 "$@"
