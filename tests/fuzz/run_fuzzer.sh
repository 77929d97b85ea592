#!/bin/sh
# Runs one libFuzzer target for a bounded time from the committed seed corpus.
# Usage: run_fuzzer.sh FUZZER SEED_CORPUS_DIR DEFAULT_SECONDS WORK_DIR
# OMNI_FUZZ_SECONDS overrides the duration. New inputs go to WORK_DIR/corpus, crash
# reproducers to WORK_DIR/artifacts; the committed seed corpus is only read.
set -eu
fuzzer=$1 seeds=$2 seconds=${OMNI_FUZZ_SECONDS:-$3} work=$4
mkdir -p "$work/corpus" "$work/artifacts"
exec "$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$work/artifacts/" "$work/corpus" "$seeds"
