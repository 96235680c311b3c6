#!/bin/sh
# Instructions per SB-MPC decision, counted by callgrind inside Sbmpc::decide only
# (repeatable on a loaded machine, unlike wall time). Needs valgrind
# (apt-get install valgrind) and a build with PELORUS_BUILD_BENCHMARKS=ON.
#
#   plugins/sbmpc/bench/callgrind.sh BUILD_DIR [OBSTACLES BRANCHES [hold|los [steady|noquasi|full
#                                     [auto|reference|portable|sse2|avx2]]]]
#
# Defaults: 5 obstacles x 1 branch, course hold, the planner's defaults (steady: the
# steady-state path and the LOS quasi-steady phase; noquasi: the steady-state path only;
# full: everything integrated), the cost kernel the CPU allows (auto; reference: the scalar
# cost loop). Prints the total per decision and the own-ship predictor's share.
set -eu
build=${1:?usage: callgrind.sh BUILD_DIR [OBSTACLES BRANCHES [hold|los [steady|noquasi|full [KERNEL]]]]}
obstacles=${2:-5}
branches=${3:-1}
guidance=${4:-hold}
mode=${5:-steady}
kernel=${6:-auto}
decisions=10
bin="$build/plugins/sbmpc/bench_sbmpc"
[ -x "$bin" ] || { echo "callgrind.sh: $bin not found (ninja -C $build bench_sbmpc)" >&2; exit 2; }
command -v valgrind >/dev/null 2>&1 || { echo "callgrind.sh: valgrind not installed" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
valgrind --tool=callgrind --toggle-collect='pelorus::sbmpc::Sbmpc::decide*' \
  --callgrind-out-file="$work/cg.out" \
  "$bin" --decisions "$decisions" "$obstacles" "$branches" "$guidance" "$mode" "$kernel" \
  2>"$work/log" >/dev/null
total=$(sed -n 's/.*Collected : \([0-9]*\).*/\1/p' "$work/log")
pred=$(callgrind_annotate --inclusive=yes "$work/cg.out" 2>/dev/null |
  grep -m1 'marine::predict_own_ship' | awk '{gsub(",", "", $1); print $1}')
awk -v t="$total" -v p="${pred:-0}" -v n="$decisions" -v o="$obstacles" -v b="$branches" \
  -v g="$guidance" -v m="$mode" -v k="$kernel" 'BEGIN {
    printf "%s x %s branches, %s, %s, kernel %s: %.2f M instructions per decision", o, b, g, m, k,
      t / n / 1e6;
    printf " (own-ship predictor %.2f M, rest %.2f M)\n", p / n / 1e6, (t - p) / n / 1e6 }'
