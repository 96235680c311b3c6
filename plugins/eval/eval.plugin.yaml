# Human-readable mirror of the compiled command table (src/eval_plugin.cpp).
# This library provides no graph nodes, only subcommands of `pelorus`.
library: pelorus_eval.so
nodes: []
commands:
  - name: eval-png
    summary: "render eval plot SVGs to PNG (SVG PNG pairs; used by `pelorus eval`)"
    usage: "pelorus eval-png SVG PNG [SVG PNG]..."
  - name: eval
    summary: "run scenario suites x seeds in parallel, score safety and COLREGs, write summary.json and an HTML report"
    usage: "pelorus eval SCENARIO... --out DIR [--graph CONFIG] [--seeds N] [--jobs J] [--duration S] [--set node.param=value]... [--force] [--no-report] [--no-png] [--discard-recordings] [--reanalyse] [--track-loss ID:START_S:DURATION_S]... [--false-plots RATE[:SCANS[:MAX_RANGE_M]]] [--radar-noise SCALE] [--non-cooperating] [--radar-node NAME]... [--d-safe M] [--r-detect M] [--truth-topic T] [--colav-topic T] [--guidance-topic T] [--diagnostics-topic T] [--tracks-topic T]"
  - name: replay
    summary: "re-run an eval recording's run with overrides (e.g. SB-MPC params) and compare the metrics"
    usage: "pelorus replay RECORDING [--graph CONFIG] [--set node.param=value]... [--out DIR] [--duration S] [--name NAME]"
