# Generated from the descriptors compiled into pelorus_los_guidance.so by `pelorus plugins --manifest`
# (scripts/manifests.sh); do not edit: change the plugin's descriptor and regenerate.
# CTest's manifest check fails when this file and the library disagree.
library: pelorus_los_guidance
plugins:
  - id: org.pelorus.los_guidance
    kind: guidance
    name: LOS guidance
    vendor: Pelorus
    version: 0.1.0
    description: Lookahead line-of-sight waypoint following (desired course and speed per leg)
    inputs:
      - {name: nav, id: 395242994, schema: pelorus.msg.NavState/1, required: true, description: own-ship position}
    outputs:
      - {name: guidance, id: 2009492183, schema: pelorus.msg.GuidanceReference/1, description: "chi_d, u_d, cross-track error, active leg"}
    params:
      - name: scenario
        type: path
        default: ""
        description: take the own ship's waypoints and speeds from this scenario
      - name: waypoints
        type: yaml
        description: list of {north, east, speed} [m, m, m/s] if no scenario
      - name: lookahead_m
        type: double
        default: 145
        min: 1
        max: 100000
        unit: m
        description: LOS lookahead distance Delta
      - name: switch_radius_m
        type: double
        default: 20
        min: 0
        max: 100000
        unit: m
        description: waypoint acceptance (switching) radius
      - name: switch_on_pass
        type: bool
        default: true
        description: also switch once past the waypoint along the track
      - name: max_speed_mps
        type: double
        default: 0
        min: 0
        max: 1000
        unit: m/s
        description: clamp the mission speeds to this (0 = no clamp), e.g. the vessel's top speed
commands:
  []
