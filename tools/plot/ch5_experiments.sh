#!/usr/bin/env bash
# Thesis ch. 5.6 through the real chain: the four NMPC path-following experiments (nmpc-op |
# nmpc-vv × constant | dynamic orientation, eight path, 1 m/s, N = 3), each over 5 seeds;
# prints a Markdown table of the seed averages (accuracy and NMPC solve times: the mean of the
# runs' medians and p99s, the largest maximum, all fallbacks) and writes one PNG per experiment
# (seed 1) to docs/plots/.
#   tools/plot/ch5_experiments.sh [SECONDS]      (default 60 simulated seconds per run)
# OMNI_RESULTS=DIR keeps each experiment's JSON lines (one per seed) in DIR.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/path_following_runs.sh"
path_following_table "${1:-60}" "${OMNI_RESULTS:-}" \
  "solve median [ms] | solve p99 [ms] | solve max [ms] | fallbacks / solves" \
  '"%.2f | %.2f | %.1f | %d / %d" % (avg("solve_ms_median"), avg("solve_ms_p99"),
    max(r["solve_ms_max"] for r in runs), sum(r["fallbacks"] for r in runs),
    sum(r["nmpc_solves"] for r in runs))' \
  nmpc-op nmpc-vv
