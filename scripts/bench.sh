#!/usr/bin/env bash
# Build and run every benchmark of the project; writes out/bench/summary.json
# (figure, value, unit, baseline measured in the same run) plus each raw JSON.
set -euo pipefail
cd "$(dirname "$0")/.."
PELORUS_BUILD_TYPE=Release PELORUS_BUILD_DIR=${PELORUS_BUILD_DIR:-build-release} ./scripts/build.sh -DPELORUS_BUILD_TESTS=OFF
B=${PELORUS_BUILD_DIR:-build-release}
mkdir -p out/bench
for exe in $(find "$B" -maxdepth 4 -type f -executable -name 'bench_*' | sort); do
  name=$(basename "$exe")
  echo "== $name" >&2
  "$exe" --benchmark_format=json --benchmark_out="out/bench/$name.json" --benchmark_out_format=json >/dev/null || echo "$name failed" >&2
done
python3 scripts/bench_summary.py out/bench > out/bench/summary.json
cat out/bench/summary.json
