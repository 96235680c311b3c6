#!/usr/bin/env bash
# Imazu cases 1-21 end to end through the host: configs/ground-truth.yaml (sim_world
# ground truth -> obstacle manager -> SB-MPC -> autopilot) on scenarios/imazu/imazuNN.yaml.
# Prints a Markdown table: closest approach per vessel (from sim_world's summary), time and
# side of the first manoeuvre (first ColavCommand with a non-zero offset or speed change).
#
#   plugins/sbmpc/tools/imazu_e2e.sh BUILD_DIR [WORK_DIR]
set -euo pipefail
BUILD=${1:?usage: imazu_e2e.sh BUILD_DIR [WORK_DIR]}
WORK=${2:-$(mktemp -d)}
SRC=$(cd "$(dirname "$0")/../../.." && pwd)
PEL="$BUILD/bin/pelorus"
mkdir -p "$WORK"
echo "| case | closest approach per vessel [m] | >= d_safe (185.2) | first manoeuvre [s] | first action |"
echo "|---|---|---|---|---|"
for i in $(seq -w 1 21); do
  cfg="$WORK/imazu$i.yaml"
  printf 'include: %s/configs/ground-truth.yaml\nvars: {scenario: %s/scenarios/imazu/imazu%s.yaml}\n' \
    "$SRC" "$SRC" "$i" > "$cfg"
  log=$("$PEL" run "$cfg" --plugin-path "$BUILD/plugins" --record "$WORK/imazu$i.mcap" 2>&1 || true)
  closest=$(echo "$log" | grep -o "closest approach to [^;]*" | sed -E "s/closest approach to '([^']*)' \(id ([0-9]+)\) ([0-9.]+) m at t=([0-9.]+) s/\3/" | paste -sd' ' -)
  ok=yes
  for d in $closest; do awk -v d="$d" 'BEGIN{exit !(d < 185.2)}' && ok=no; done
  "$PEL" export "$WORK/imazu$i.mcap" --topic /colav/colav --format csv --out "$WORK/imazu$i.csv" >/dev/null 2>&1 || true
  first=$(awk -F, 'NR>1 && ($5+0 != 0 || $6+0 != 1) {printf "%.0f|%s%.0f deg, u %.1f", $2/1e9, ($5>0?"starboard +":($5<0?"port ":"speed ")), $5*57.29578, $6; exit}' "$WORK/imazu$i.csv" 2>/dev/null || true)
  [ -z "$first" ] && first="-|none"
  echo "| $i | ${closest:-run failed} | $ok | ${first%%|*} | ${first#*|} |"
done
