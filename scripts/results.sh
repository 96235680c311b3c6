#!/usr/bin/env bash
# Measures the headline campaigns of docs/results.md and regenerates it from their
# campaign.json / summary.json (nothing in docs/results.md is typed by hand).
#
#   scripts/results.sh [CAMPAIGN...]    # default: all, in the order below
#
# Campaigns (realistic world, the default of `pelorus eval`; the generated test suite was
# never used for tuning):
#   test-radar   generated test suite (300) through the full radar chain (configs/default.yaml)
#   test-gt      generated test suite (300), ground-truth obstacles (configs/ground-truth.yaml)
#   imazu-gt     Imazu 1-22 x 10 perturbed seeds, ground truth
#   imazu-radar  Imazu 1-22 x 3 perturbed seeds, full radar chain
#   paper-radar  the paper's three field runs x 10 seeds, full radar chain
#   trondheim    the Trondheimsfjord set (land), full radar chain
# Results go to out/results/<campaign>/; PELORUS_JOBS sets the parallel runs (default nproc).
# Campaigns not named keep their section in docs/results.md (each names its own commit).
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${PELORUS_BIN:-build/bin/pelorus}
[ -x "$bin" ] || ./scripts/build.sh
jobs=${PELORUS_JOBS:-$(nproc)}
all=(test-gt test-radar imazu-gt paper-radar trondheim imazu-radar)
want=("$@")
[ ${#want[@]} -eq 0 ] && want=("${all[@]}")
common=(--jobs "$jobs" --no-png --discard-recordings --force)
# The tree the binaries were built from (taken once: a campaign can outlast a commit).
commit="$(git rev-parse --short HEAD)$(git diff --quiet HEAD -- . ':!docs' ':!out' || echo -dirty)"
for c in "${want[@]}"; do
  out=out/results/$c
  case $c in
    test-radar) args=(scenarios/generated/test --graph configs/default.yaml) ;;
    test-gt) args=(scenarios/generated/test --graph configs/ground-truth.yaml) ;;
    imazu-gt) args=(scenarios/imazu --graph configs/ground-truth.yaml --seeds 10) ;;
    imazu-radar) args=(scenarios/imazu --graph configs/default.yaml --seeds 3) ;;
    paper-radar) args=(scenarios/paper --graph configs/default.yaml --seeds 10) ;;
    trondheim) args=(scenarios/trondheim --graph configs/default.yaml) ;;
    *) echo "results.sh: unknown campaign '$c' (known: ${all[*]})" >&2; exit 2 ;;
  esac
  mkdir -p "$out"
  echo "results.sh: $c -> $out" >&2
  start=$(date +%s)
  "$bin" eval "${args[@]}" "${common[@]}" --out "$out" > "$out/eval.stdout" 2> "$out/eval.stderr" || {
    echo "results.sh: campaign $c failed, see $out/eval.stderr" >&2; exit 1; }
  end=$(date +%s)
  printf '{"campaign": "%s", "command": "pelorus eval %s", "jobs": %s, "wall_s": %s, "cores": %s, "commit": "%s"}\n' \
    "$c" "${args[*]}" "$jobs" "$((end - start))" "$(nproc)" \
    "$commit" > "$out/meta.json"
done
python3 scripts/results_table.py out/results docs/results.md
echo "results.sh: wrote docs/results.md" >&2
