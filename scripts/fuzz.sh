#!/usr/bin/env bash
# Builds every libFuzzer target with clang and runs each for a share of a bounded total time:
#   scripts/fuzz.sh [TOTAL_SECONDS=180] [BUILD_DIR]
# Targets: the radar decoders (datagram, capture, HALO), the graph loader + resolver, the scenario
# loader, the MCAP reader and the NMEA/AIS decoder. Seeds come from the repository's own files
# (configs, scenarios, a fresh recording, data/). Exit status is non-zero if a target crashes;
# the reproducer is left in BUILD_DIR/fuzz/artifacts (turn it into a regression test).
set -euo pipefail
total=${1:-180}
root=$(cd "$(dirname "$0")/.." && pwd)
build=${2:-${PELORUS_FUZZ_BUILD:-$root/build-fuzz}}
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DPELORUS_FUZZ=ON -DPELORUS_BUILD_TESTS=OFF -DPELORUS_BUILD_BENCHMARKS=OFF >/dev/null
ninja -C "$build" radar_fuzz_datagram radar_fuzz_capture radar_fuzz_halo radar_fuzz_corpus \
  host_fuzz_graph host_fuzz_mcap scenario_fuzz nmea_fuzz >/dev/null
work="$build/fuzz"
mkdir -p "$work/artifacts"
# Seed corpora from files already in the tree.
seed() {  # name files...
  local dir="$work/seed_$1"; shift
  mkdir -p "$dir"
  for f in "$@"; do [[ -f "$f" ]] && cp -f "$f" "$dir/$(echo "$f" | md5sum | cut -c1-16)"; done
  return 0
}
seed graph "$root"/configs/*.yaml "$root"/tests/framework/configs/*.yaml
seed scenario "$root"/scenarios/*/*.yaml
seed nmea $(find "$root/data" -name '*.nmea' | head -20)
mkdir -p "$work/seed_mcap"
# A real recording as the MCAP seed, from the regular build (CI has just built it).
host=${PELORUS_BIN:-$root/build/bin/pelorus}
if [[ -x "$host" && ! -s "$work/seed_mcap/head.mcap" ]]; then
  "$host" run "$root/configs/ground-truth.yaml" --duration 20 \
    --record "$work/seed_mcap/run.mcap" --log-level error >/dev/null 2>&1 || true
  # Keep seeds small: libFuzzer mutates better on short inputs.
  if [[ -s "$work/seed_mcap/run.mcap" ]]; then
    head -c 60000 "$work/seed_mcap/run.mcap" > "$work/seed_mcap/head.mcap"
    rm -f "$work/seed_mcap/run.mcap"
  fi
  # Stored (uncompressed) small chunks too: mutations then reach the records inside chunks.
  printf 'include: %s\nrecord_compression: none\nrecord_chunk_kib: 2\n' \
    "$root/configs/ground-truth.yaml" > "$work/stored.yaml"
  "$host" run "$work/stored.yaml" --duration 5 --record "$work/seed_mcap/stored.mcap" \
    --log-level error >/dev/null 2>&1 || true
fi
targets=(
  "libs/radar_simrad/radar_fuzz_datagram $build/libs/radar_simrad/fuzz_corpus/datagram 20000"
  "libs/radar_simrad/radar_fuzz_capture $build/libs/radar_simrad/fuzz_corpus/capture 70000"
  "libs/radar_simrad/radar_fuzz_halo $build/libs/radar_simrad/fuzz_corpus/halo 34000"
  "framework/host_fuzz_graph $work/seed_graph 8192"
  "framework/host_fuzz_mcap $work/seed_mcap 65536"
  "libs/scenario/scenario_fuzz $work/seed_scenario 16384"
  "libs/nmea/nmea_fuzz $work/seed_nmea 4096"
)
share=$(( total / ${#targets[@]} ))
(( share >= 5 )) || share=5
status=0
for t in "${targets[@]}"; do
  read -r bin seeds maxlen <<<"$t"
  name=$(basename "$bin")
  mkdir -p "$work/corpus_$name"
  echo "fuzz: $name for ${share}s"
  # -timeout flags a single input that takes > 10 s (a hang); rss bounds memory (a bomb).
  "$build/$bin" "$work/corpus_$name" "$seeds" -max_total_time="$share" -max_len="$maxlen" \
    -rss_limit_mb=2048 -timeout=10 -print_final_stats=0 -artifact_prefix="$work/artifacts/$name-" \
    >"$work/$name.log" 2>&1 || { status=1; echo "fuzz: $name FAILED (see $work/$name.log)"; tail -30 "$work/$name.log"; }
done
exit $status
