#!/usr/bin/env bash
# Builds omniteam and runs every test (unit, integration, fuzz). The exit status is the tests'.
# Extra arguments go to ctest, e.g. `deploy/test.sh -L unit` for the fast part alone.
# OMNI_SANITIZE=1 builds with ASan + UBSan into build-asan/.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

omni_setup
export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/ccache}
start=$(date +%s)
omni_build
echo "test.sh: build took $(( $(date +%s) - start )) s"

cd "$OMNI_BUILD"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:new_delete_type_mismatch=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
exec ctest --output-on-failure --no-tests=error -j"$OMNI_JOBS" "$@"
