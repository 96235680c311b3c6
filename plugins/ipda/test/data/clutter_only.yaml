# Clutter-only scenario for the tracker (plugins/ipda): the own ship alone on open water for
# 30 minutes, so every confirmed track is a false one. Used with
#   pelorus run configs/plots.yaml --set scenario=... (see plugins/ipda/README.md);
# test/test_sim.cpp runs the same geometry through the IPDA core directly.
schema: pelorus.scenario/1
name: "ipda_clutter_only"
description: "Own ship alone at 10 kn for 30 min (no other vessels, no land): false-track check"
duration_s: 1800
origin: {lat_deg: 63.44, lon_deg: 10.40}
own_ship:
  name: "own ship"
  vessel: "../../../../configs/vessels/telemetron.yaml"
  length_m: 8.45
  width_m: 2.71
  start: {north_m: 0, east_m: 0, course_deg: 0, speed_mps: 5.14}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.14}
    - {north_m: 10000, east_m: 0, speed_mps: 5.14}
vessels: []
