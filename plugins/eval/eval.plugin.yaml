# Generated from the descriptors compiled into pelorus_eval.so by `pelorus plugins --manifest`
# (scripts/manifests.sh); do not edit: change the plugin's descriptor and regenerate.
# CTest's manifest check fails when this file and the library disagree.
library: pelorus_eval
plugins:
  []
commands:
  - {name: eval, summary: "run scenario suites x seeds in parallel, score safety and COLREGs, write summary.json and an HTML report"}
  - {name: eval-png, summary: render eval plot SVGs to PNG (SVG PNG pairs; used by `pelorus eval`)}
  - {name: replay, summary: re-run an eval recording's run with overrides (e.g. SB-MPC params) and compare the metrics}
