schema: pelorus.scenario/1
name: "ho_284"
description: "generated HO (seed 3003, index 284): HO colregs CPA 127.8 m at 390 s"
duration_s: 630
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 208.654945, speed_mps: 4.33}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.33}
    - {north_m: -4148.843451, east_m: -2267.186898, speed_mps: 4.33}
vessels:
  - name: "HO 1"
    length_m: 21.7
    width_m: 5.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2286.931221, east_m: -841.996738, course_deg: 11.232613, speed_mps: 1.9758}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
