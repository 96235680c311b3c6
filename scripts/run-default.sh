#!/usr/bin/env bash
# The main job: build, then run the default closed-loop simulation (spoke-level Simrad 4G
# radar -> plot extraction -> IPDA -> obstacle manager -> SB-MPC -> LOS + autopilot on the
# Telemetron-class boat, paper Fig. 4 scenario), then score it and write the HTML report.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
mkdir -p out
./build/bin/pelorus run configs/default.yaml --record out/default.mcap "$@"
# Scoring re-runs the same graph and seed in a worker and writes the report.
./build/bin/pelorus eval scenarios/paper/fig4_noncooperating_headon_crossing_port.yaml \
  --graph configs/default.yaml --seeds 1 --force --out out/default-eval
echo
echo "recording: out/default.mcap   (topics: ./build/bin/pelorus export out/default.mcap --list)"
echo "summary:   out/default-eval/summary.json"
echo "report:    out/default-eval/report.html"
