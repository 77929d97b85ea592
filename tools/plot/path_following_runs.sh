# shellcheck shell=bash
# Sourced by tools/plot/ch4_experiments.sh and ch5_experiments.sh (not run on its own): the
# path-following experiments through the real chain, each over 5 seeds, as a Markdown table of
# the seed averages, and one PNG per experiment (seed 1) in docs/plots/.
# Sets root, bin (OMNI_BUILD=DIR: DIR/bin, default build/bin), out and work (a temporary
# directory, removed on exit).
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
bin="${OMNI_BUILD:-$root/build}/bin"
out="$root/docs/plots"; mkdir -p "$out"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT

# path_following_table SECONDS RESULTS COLUMNS CELLS CONTROLLER...
#   Prints the table's head: controller, θ_d, the six accuracy columns, then COLUMNS ("a | b").
#   Then for each CONTROLLER × constant | dynamic orientation: `omni-experiment path-following`
#   for seeds 1-5 of SECONDS simulated seconds each; one row: the accuracy averages, then the
#   string the Python expression CELLS makes of the runs ("x | y"; runs: the seeds' JSON objects,
#   avg(key): their mean); copies the experiment's JSON lines (one per seed) into the directory
#   RESULTS unless it is ""; plots seed 1's trace.
path_following_table() {
  local seconds=$1 results=$2 columns=$3 cells=$4; shift 4
  local c o seed n i
  echo "| controller | θ_d | max dist. [m] | RMS dist. [m] | max orient. [rad] | RMS orient. [rad] | max wheel [m/s] | saturated | $columns |"
  n=$(( 9 + $(tr -cd '|' <<<"$columns" | wc -c) ))
  printf '|'; for (( i = 0; i < n; ++i )); do printf -- '---|'; done; echo
  for c in "$@"; do
    for o in constant dynamic; do
      for seed in 1 2 3 4 5; do
        "$bin/omni-experiment" path-following --controller "$c" --orientation "$o" --seed "$seed" \
          --seconds "$seconds" --json --log-dir "$work/logs" --trace "$work/$c-$o-$seed.csv" >> "$work/$c-$o.jsonl"
      done
      /usr/bin/python3 - "$work/$c-$o.jsonl" "$c" "$o" "$cells" <<'PY'
import json, sys
runs = [json.loads(l) for l in open(sys.argv[1])]
avg = lambda k: sum(r[k] for r in runs) / len(runs)
print("| %s | %s | %.3f | %.3f | %.3f | %.3f | %.2f | %.3f | %s |" % (
    sys.argv[2], sys.argv[3], avg("max_distance_error_m"), avg("rms_distance_error_m"),
    avg("max_orientation_error_rad"), avg("rms_orientation_error_rad"), avg("max_wheel_speed_mps"),
    avg("saturated_fraction"), eval(sys.argv[4])))
PY
      if [ -n "$results" ]; then mkdir -p "$results"; cp "$work/$c-$o.jsonl" "$results/"; fi
      "$root/tools/plot/plot_path_following.py" "$work/$c-$o-1.csv" "$out/path_following_${c}_${o}.png" \
        --title "omni-experiment path-following --controller $c --orientation $o (seed 1)"
    done
  done
}
