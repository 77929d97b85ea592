#!/usr/bin/env bash
# Thesis ch. 5.6 through the real chain: the four NMPC path-following experiments (nmpc-op |
# nmpc-vv × constant | dynamic orientation, eight path, 1 m/s, N = 3), each over 5 seeds;
# prints a Markdown table of the seed averages (accuracy and NMPC solve times: the mean of the
# runs' medians and p99s, the largest maximum, all fallbacks) and writes one PNG per experiment
# (seed 1) to docs/plots/.
#   tools/plot/ch5_experiments.sh [SECONDS]      (default 60 simulated seconds per run)
# OMNI_RESULTS=DIR keeps each experiment's JSON lines (one per seed) in DIR.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
bin="${OMNI_BUILD:-$root/build}/bin"
out="$root/docs/plots"; mkdir -p "$out"
seconds=${1:-60}
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
echo "| controller | θ_d | max dist. [m] | RMS dist. [m] | max orient. [rad] | RMS orient. [rad] | max wheel [m/s] | saturated | solve median [ms] | solve p99 [ms] | solve max [ms] | fallbacks / solves |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
for c in nmpc-op nmpc-vv; do
  for o in constant dynamic; do
    for seed in 1 2 3 4 5; do
      "$bin/omni-experiment" path-following --controller "$c" --orientation "$o" --seed "$seed" \
        --seconds "$seconds" --json --log-dir "$work/logs" --trace "$work/$c-$o-$seed.csv" >> "$work/$c-$o.jsonl"
    done
    /usr/bin/python3 - "$work/$c-$o.jsonl" "$c" "$o" <<'PY'
import json, sys
runs = [json.loads(l) for l in open(sys.argv[1])]
avg = lambda k: sum(r[k] for r in runs) / len(runs)
print("| %s | %s | %.3f | %.3f | %.3f | %.3f | %.2f | %.3f | %.2f | %.2f | %.1f | %d / %d |" % (
    sys.argv[2], sys.argv[3], avg("max_distance_error_m"), avg("rms_distance_error_m"),
    avg("max_orientation_error_rad"), avg("rms_orientation_error_rad"), avg("max_wheel_speed_mps"),
    avg("saturated_fraction"), avg("solve_ms_median"), avg("solve_ms_p99"),
    max(r["solve_ms_max"] for r in runs), sum(r["fallbacks"] for r in runs),
    sum(r["nmpc_solves"] for r in runs)))
PY
    if [ -n "${OMNI_RESULTS:-}" ]; then mkdir -p "$OMNI_RESULTS"; cp "$work/$c-$o.jsonl" "$OMNI_RESULTS/"; fi
    "$root/tools/plot/plot_path_following.py" "$work/$c-$o-1.csv" "$out/path_following_${c}_${o}.png" \
      --title "omni-experiment path-following --controller $c --orientation $o (seed 1)"
  done
done
