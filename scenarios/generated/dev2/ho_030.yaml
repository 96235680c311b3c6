schema: pelorus.scenario/1
name: "ho_030"
description: "generated HO (seed 3003, index 30): HO colregs CPA 244.4 m at 318 s"
duration_s: 560
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 292.556377, speed_mps: 6.02}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.02}
    - {north_m: 2060.351049, east_m: -4960.316824, speed_mps: 6.02}
vessels:
  - name: "HO 1"
    length_m: 31.6
    width_m: 6.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 821.947415, east_m: -4703.300646, course_deg: 96.466543, speed_mps: 9.136606}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
