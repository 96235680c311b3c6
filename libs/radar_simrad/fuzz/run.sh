#!/usr/bin/env bash
# Builds the radar_simrad fuzz targets (datagram, capture, HALO) with clang/libFuzzer and runs
# each for a third of SECONDS.
#   libs/radar_simrad/fuzz/run.sh SECONDS [BUILD_DIR]
# The corpora are seeded from the real captures (data) at build time. Exit status is
# non-zero if a target crashes (the reproducer is left in BUILD_DIR/radar_fuzz/artifacts).
set -euo pipefail
secs=${1:?usage: run.sh SECONDS [BUILD_DIR]}
root=$(cd "$(dirname "$0")/../../.." && pwd)
# Inside the checkout (build*/ is ignored by git): a folder next to it would be shared by every
# clone on the machine and refuse a cache configured from another source tree.
build=${2:-${PELORUS_FUZZ_BUILD:-$root/build-fuzz}}
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DPELORUS_FUZZ=ON -DPELORUS_BUILD_TESTS=OFF -DPELORUS_BUILD_BENCHMARKS=OFF >/dev/null
ninja -C "$build" radar_fuzz_datagram radar_fuzz_capture radar_fuzz_halo radar_fuzz_corpus
work="$build/radar_fuzz"
mkdir -p "$work/artifacts" "$work/corpus_datagram" "$work/corpus_capture" "$work/corpus_halo"
half=$(( (secs + 2) / 3 ))
status=0
run() {  # target seed_dir work_corpus max_len
  "$build/libs/radar_simrad/$1" "$3" "$2" -max_total_time="$half" -max_len="$4" \
    -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 -artifact_prefix="$work/artifacts/$1-" \
    || status=1
}
run radar_fuzz_datagram "$build/libs/radar_simrad/fuzz_corpus/datagram" "$work/corpus_datagram" 20000
run radar_fuzz_capture "$build/libs/radar_simrad/fuzz_corpus/capture" "$work/corpus_capture" 70000
run radar_fuzz_halo "$build/libs/radar_simrad/fuzz_corpus/halo" "$work/corpus_halo" 34000
exit $status
