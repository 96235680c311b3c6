#!/usr/bin/env bash
# The main job: build, then run the default closed-loop simulation (radar -> IPDA ->
# obstacle manager -> SB-MPC -> autopilot on the paper's Fig. 4 scenario) and report.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
mkdir -p out
./build/bin/pelorus run configs/default.yaml --record out/default.mcap "$@"
if ./build/bin/pelorus --help 2>/dev/null | grep -q '^  eval '; then
  ./build/bin/pelorus eval configs/scenarios/default.yaml --graph configs/default.yaml --seeds 1 --out out/default-eval \
    || echo "report step failed (see above)" >&2
fi
echo "recording: out/default.mcap  (inspect with: ./build/bin/pelorus export out/default.mcap --list)"
[[ -f out/default-eval/report.html ]] && echo "report:    out/default-eval/report.html"
exit 0
