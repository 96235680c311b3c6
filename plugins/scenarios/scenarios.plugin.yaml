# Human-readable mirror of the compiled command table (src/scenarios_plugin.cpp).
# This library provides no graph nodes, only a subcommand of `pelorus`.
library: pelorus_scenarios.so
nodes: []
commands:
  - name: scenarios
    summary: "generate labelled COLREGs encounter suites (pelorus.scenario/1 files + labels.json)"
    usage: "pelorus scenarios generate --types HO,CR_GW,CR_SO,OT_ing,OT_en,MS --count N --seed S --out DIR [--vessel FILE] [--own-speed MIN:MAX] [--d-safe M] [--cpa-max-factor F] [--tcpa MIN:MAX] [--non-cooperating SHARE] [--force]"
