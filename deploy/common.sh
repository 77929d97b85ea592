# Shared by deploy/*.sh: the repo root, package set-up and the configured build.
# Source it; it defines OMNI_ROOT, OMNI_BUILD and omni_build TARGET....

OMNI_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
if [ "${OMNI_SANITIZE:-0}" = "1" ]; then
  OMNI_BUILD=${OMNI_BUILD:-$OMNI_ROOT/build-asan}
  OMNI_CMAKE_ARGS=(-DOMNI_SANITIZE=ON -DCMAKE_BUILD_TYPE=Debug)
else
  OMNI_BUILD=${OMNI_BUILD:-$OMNI_ROOT/build}
  OMNI_CMAKE_ARGS=(-DCMAKE_BUILD_TYPE=RelWithDebInfo)
fi
OMNI_JOBS=${OMNI_JOBS:-2}

# Installs missing Debian packages (setup.sh is a no-op when everything is there).
omni_setup() {
  bash "$OMNI_ROOT/deploy/setup.sh"
}

# Configures (once) and builds the given targets, or everything.
omni_build() {
  if [ ! -f "$OMNI_BUILD/build.ninja" ]; then
    cmake -S "$OMNI_ROOT" -B "$OMNI_BUILD" -G Ninja "${OMNI_CMAKE_ARGS[@]}" >/dev/null
  fi
  local targets=()
  for t in "$@"; do targets+=(--target "$t"); done
  cmake --build "$OMNI_BUILD" -j"$OMNI_JOBS" "${targets[@]}"
}

# Prints lines FIRST..LAST of the calling script's header comment (its usage) without the "# ".
omni_usage() {
  sed -n "$1,$2p" "$0" | sed 's/^# \{0,1\}//'
}

# omni_help_if_asked FIRST LAST ARGS...: omni_usage FIRST LAST and exit 0 if -h or --help is
# among ARGS.
omni_help_if_asked() {
  local first=$1 last=$2
  shift 2
  for arg in "$@"; do
    case "$arg" in
      -h|--help) omni_usage "$first" "$last"; exit 0 ;;
    esac
  done
}
