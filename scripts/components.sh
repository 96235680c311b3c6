#!/usr/bin/env bash
# Checks that components build alone: for each NAME, configures a scratch build with
# -DPELORUS_COMPONENTS=NAME (the framework plus what NAME needs, framework/cmake/PelorusComponents.cmake)
# and, with --build, builds it (--no-tests: without the component's tests). No NAME = every
# plugin (configure only unless --build).
#   scripts/components.sh [--build] [--no-tests] [--keep] [NAME...]
# Scratch builds go to $PELORUS_COMPONENTS_DIR/build-NAME (default: a temporary folder, removed
# unless --keep). Beside the main build folder, they share its ccache entries (CCACHE_NOHASHDIR=1).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=0 keep=0 tests=ON names=()
for a in "$@"; do
  case $a in
    --build) build=1 ;;
    --keep) keep=1 ;;
    --no-tests) tests=OFF ;;
    -*) echo "unknown option $a" >&2; exit 2 ;;
    *) names+=("$a") ;;
  esac
done
if [[ ${#names[@]} -eq 0 ]]; then
  for d in "$root"/plugins/*/CMakeLists.txt; do names+=("$(basename "$(dirname "$d")")"); done
fi
work=${PELORUS_COMPONENTS_DIR:-$(mktemp -d /tmp/pelorus-components.XXXXXX)}
mkdir -p "$work"
[[ $keep -eq 1 || -n ${PELORUS_COMPONENTS_DIR:-} ]] || trap 'rm -rf "$work"' EXIT
status=0
for n in "${names[@]}"; do
  b="$work/build-${n//\//-}"
  mkdir -p "$b"
  if ! cmake -S "$root" -B "$b" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPELORUS_COMPONENTS="$n" \
       -DPELORUS_BUILD_TESTS=$tests -DPELORUS_BUILD_BENCHMARKS=OFF >"$b/configure.log" 2>&1; then
    echo "FAIL configure $n (log: $b/configure.log)"; tail -20 "$b/configure.log"; status=1; continue
  fi
  if [[ $build -eq 1 ]] && ! cmake --build "$b" -j"$(nproc)" >"$b/build.log" 2>&1; then
    echo "FAIL build $n (log: $b/build.log)"; grep -m5 -E 'error|Error' "$b/build.log" || true; status=1; continue
  fi
  echo "ok   $n: $(grep -o 'building the framework and .*' "$b/configure.log")"
done
if [[ $status -ne 0 ]]; then keep=1; trap - EXIT; echo "scratch builds kept in $work"; fi
exit $status
