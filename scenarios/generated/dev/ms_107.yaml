schema: pelorus.scenario/1
name: "ms_107"
description: "generated MS (seed 1001, index 107): HO colregs CPA 203.2 m at 356 s; HO colregs CPA 36.3 m at 314 s"
duration_s: 600
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 264.555243, speed_mps: 5.73}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.73}
    - {north_m: -515.98991, east_m: -5413.464548, speed_mps: 5.73}
vessels:
  - name: "HO 1"
    length_m: 38.2
    width_m: 12.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1117.653016, east_m: -4476.733622, course_deg: 73.736122, speed_mps: 7.261741}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "HO 2"
    length_m: 30.1
    width_m: 6.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 740.942603, east_m: -3770.238018, course_deg: 115.649892, speed_mps: 6.970682}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
