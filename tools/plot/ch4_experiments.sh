#!/usr/bin/env bash
# Thesis ch. 4.4 through the real chain: the four path-following experiments (op | vv ×
# constant | dynamic orientation, eight path, 1 m/s), each over 5 seeds; prints a Markdown table
# of the seed averages and writes one PNG per experiment (seed 1) to docs/plots/.
#   tools/plot/ch4_experiments.sh [SECONDS]      (default 60 simulated seconds per run)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
bin="${OMNI_BUILD:-$root/build}/bin"
out="$root/docs/plots"; mkdir -p "$out"
seconds=${1:-60}
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
echo "| controller | θ_d | max dist. [m] | RMS dist. [m] | max orient. [rad] | RMS orient. [rad] | max wheel [m/s] | saturated | sim speed |"
echo "|---|---|---|---|---|---|---|---|---|"
for c in op vv; do
  for o in constant dynamic; do
    for seed in 1 2 3 4 5; do
      "$bin/omni-experiment" path-following --controller "$c" --orientation "$o" --seed "$seed" \
        --seconds "$seconds" --json --log-dir "$work/logs" --trace "$work/$c-$o-$seed.csv" >> "$work/$c-$o.jsonl"
    done
    /usr/bin/python3 - "$work/$c-$o.jsonl" "$c" "$o" <<'PY'
import json, sys
runs = [json.loads(l) for l in open(sys.argv[1])]
avg = lambda k: sum(r[k] for r in runs) / len(runs)
print("| %s | %s | %.3f | %.3f | %.3f | %.3f | %.2f | %.3f | %.1f |" % (
    sys.argv[2], sys.argv[3], avg("max_distance_error_m"), avg("rms_distance_error_m"),
    avg("max_orientation_error_rad"), avg("rms_orientation_error_rad"), avg("max_wheel_speed_mps"),
    avg("saturated_fraction"), avg("sim_speed")))
PY
    "$root/tools/plot/plot_path_following.py" "$work/$c-$o-1.csv" "$out/path_following_${c}_${o}.png" \
      --title "omni-experiment path-following --controller $c --orientation $o (seed 1)"
  done
done
