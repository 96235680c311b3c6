#!/usr/bin/env bash
# Benchmark (not a test): the full Imazu suite (scenarios/imazu, 21 cases x 10 seeds) through the
# full radar chain of configs/default.yaml (spoke-level Simrad 4G simulator -> CA-CFAR plot
# extraction -> IPDA -> obstacle manager -> SB-MPC), 2 parallel runs. Prints the wall time and
# the suite summary; the target is < 15 min on a 2-core machine.
#
# usage: plugins/eval/bench/imazu_full.sh [OUT_DIR] [extra pelorus eval options...]
#   PELORUS  path of the pelorus binary (default: build/bin/pelorus, then `pelorus` on PATH)
#   JOBS     parallel runs (default 2)   SEEDS  seeds per case (default 10)
# The output folder is emptied first (a resumed suite would not measure anything).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
out="${1:-$root/out/imazu-full}"
shift || true
bin="${PELORUS:-}"
if [[ -z "$bin" ]]; then
  if [[ -x "$root/build/bin/pelorus" ]]; then bin="$root/build/bin/pelorus"; else bin="$(command -v pelorus || true)"; fi
fi
[[ -n "$bin" && -x "$bin" ]] || { echo "imazu_full.sh: no pelorus binary (set PELORUS=...)" >&2; exit 1; }
rm -rf "$out"
mkdir -p "$out"
cd "$root"
cmd=("$bin" eval scenarios/imazu --graph configs/default.yaml --seeds "${SEEDS:-10}" --jobs "${JOBS:-2}"
     --discard-recordings --out "$out" "$@")
echo "imazu_full.sh: ${cmd[*]}" >&2
start=$(date +%s.%N)
rc=0
"${cmd[@]}" > "$out/table.txt" || rc=$?
end=$(date +%s.%N)
wall=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.1f", b - a }')
# CPU time of everything the suite ran (children of this shell): on a shared machine the wall
# time depends on the other load, CPU / 2 is what two free cores would take.
times > "$out/times.txt"
cpu=$(tail -n 1 "$out/times.txt" | awk '{ split($1, u, /[ms]/); split($2, s, /[ms]/); printf "%.1f", u[1] * 60 + u[2] + s[1] * 60 + s[2] }')
tail -n 3 "$out/table.txt"
# One-line digest of summary.json (python3 is only used for this printout).
if command -v python3 >/dev/null; then
  python3 - "$out/summary.json" <<'PY'
import json, sys
runs = json.load(open(sys.argv[1]))
ok = [r for r in runs if r.get("error") is None]
sides = {}
for r in ok:
    sides[r["first_manoeuvre_side"]] = sides.get(r["first_manoeuvre_side"], 0) + 1
md = min((r["min_distance_m"] for r in ok), default=float("nan"))
worst = min(ok, key=lambda r: r["min_distance_m"])["name"] if ok else "-"
scores = [r["colregs_score"] for r in ok if r.get("colregs_score") is not None]
print(f"runs {len(runs)}, analysed {len(ok)}, collisions {sum(1 for r in ok if r['collision'])}, "
      f"min distance {md:.1f} m ({worst}), first manoeuvres {sides}, "
      f"mean COLREGs score {sum(scores) / max(1, len(scores)):.2f}")
PY
fi
echo "wall time: ${wall} s ($(awk -v w="$wall" 'BEGIN { printf "%dm%02ds", w / 60, w % 60 }')), CPU time (user+sys) ${cpu} s, exit code ${rc}"
exit "$rc"
