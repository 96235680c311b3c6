schema: pelorus.scenario/1
name: "ho_100"
description: "generated HO (seed 3003, index 100): HO colregs CPA 268.7 m at 842 s"
duration_s: 1090
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 278.978509, speed_mps: 4.3}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.3}
    - {north_m: 1043.599899, east_m: -6605.063834, speed_mps: 4.3}
vessels:
  - name: "HO 1"
    length_m: 23.5
    width_m: 7.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1752.600266, east_m: -5057.228291, course_deg: 120.858058, speed_mps: 2.152044}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
