#!/usr/bin/env bash
# Thesis ch. 4.4 through the real chain: the four path-following experiments (op | vv ×
# constant | dynamic orientation, eight path, 1 m/s), each over 5 seeds; prints a Markdown table
# of the seed averages and writes one PNG per experiment (seed 1) to docs/plots/.
#   tools/plot/ch4_experiments.sh [SECONDS]      (default 60 simulated seconds per run)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/path_following_runs.sh"
path_following_table "${1:-60}" "" "sim speed" '"%.1f" % avg("sim_speed")' op vv
