# Generated from the descriptors compiled into pelorus_scenarios.so by `pelorus plugins --manifest`
# (scripts/manifests.sh); do not edit: change the plugin's descriptor and regenerate.
# CTest's manifest check fails when this file and the library disagree.
library: pelorus_scenarios
plugins:
  []
commands:
  - {name: scenarios, summary: generate labelled COLREGs encounter suites (pelorus.scenario/1 files + labels.json)}
