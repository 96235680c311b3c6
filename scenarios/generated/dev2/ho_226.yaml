schema: pelorus.scenario/1
name: "ho_226"
description: "generated HO (seed 3003, index 226): HO colregs CPA 223.2 m at 541 s"
duration_s: 790
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 103.366746, speed_mps: 7.85}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.85}
    - {north_m: -1896.049634, east_m: 7979.323156, speed_mps: 7.85}
vessels:
  - name: "HO 1"
    length_m: 39.2
    width_m: 8.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1808.532151, east_m: 6585.125118, course_deg: 283.677166, speed_mps: 4.773448}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
