schema: pelorus.scenario/1
name: "ho_114"
description: "generated HO (seed 2002, index 114): HO colregs CPA 111.5 m at 858 s"
duration_s: 1100
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 307.817825, speed_mps: 4.68}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.68}
    - {north_m: 4382.816583, east_m: -5646.66475, speed_mps: 4.68}
vessels:
  - name: "HO 1"
    length_m: 16.1
    width_m: 5.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3113.765847, east_m: -7093.889139, course_deg: 97.877548, speed_mps: 4.664205}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
