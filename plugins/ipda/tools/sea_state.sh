#!/usr/bin/env bash
# False confirmed tracks per hour against sea state, in the closed loop: the own ship alone on
# open water (test/data/clutter_only.yaml, 30 min at 10 kn) through the default graph's spoke
# radar, plot extractor and IPDA in the realistic world, so every confirmed track is false.
# Prints a markdown table (plots per scan, confirmed tracks, per hour) for sea states 1-5.
#
#   plugins/ipda/tools/sea_state.sh [BUILD_DIR] [SEA_STATES...]
set -euo pipefail
cd "$(dirname "$0")/../../.."
build=${1:-build}
shift || true
states=("$@")
[ ${#states[@]} -eq 0 ] && states=(1 2 3 4 5)
bin=$build/bin/pelorus
[ -x "$bin" ] || { echo "sea_state.sh: $bin not found (build first)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
scenario=$PWD/plugins/ipda/test/data/clutter_only.yaml
echo "| sea state | plots per scan | scans | confirmed (false) tracks | per hour |"
echo "|---|---|---|---|---|"
for ss in "${states[@]}"; do
  rec=$work/ss$ss.mcap
  "$bin" run configs/default.yaml --seed 1 --duration "${PELORUS_SEA_STATE_DURATION:-1800}" --set vars.scenario="$scenario" \
    --set radar_sim.sea_state="$ss" --record "$rec" > "$work/ss$ss.log" 2>&1 ||
    { echo "sea_state.sh: run at sea state $ss failed:" >&2; tail -5 "$work/ss$ss.log" >&2; exit 1; }
  "$bin" export "$rec" --topic /plots/plots --format jsonl > "$work/plots.jsonl"
  "$bin" export "$rec" --topic /tracker/tracks --format jsonl > "$work/tracks.jsonl"
  python3 - "$ss" "$work/plots.jsonl" "$work/tracks.jsonl" <<'EOF'
import json, sys
ss, plots, tracks = sys.argv[1], sys.argv[2], sys.argv[3]
scans = n = 0
for line in open(plots):
    scans += 1
    n += len(json.loads(line).get("plots", []))
ids, t0, t1 = set(), None, None
for line in open(tracks):
    m = json.loads(line)
    t = m["header.stamp_ns"] * 1e-9
    t0 = t if t0 is None else t0
    t1 = t
    ids.update(tr["id"] for tr in m.get("tracks", []) if tr.get("status") == 1)
hours = (t1 - t0) / 3600 if t0 is not None and t1 > t0 else 0
per_h = len(ids) / hours if hours else float("nan")
print(f"| {ss} | {n / max(scans, 1):.1f} | {scans} | {len(ids)} | {per_h:.2f} |")
EOF
done
