schema: pelorus.scenario/1
name: "ot_en_100"
description: "generated OT_en (seed 1001, index 100): OT_en colregs CPA 241.5 m at 1335 s"
duration_s: 1580
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 327.030241, speed_mps: 7.09}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.09}
    - {north_m: 11076.090205, east_m: -7184.58841, speed_mps: 7.09}
vessels:
  - name: "OT_en 1"
    length_m: 27.5
    width_m: 6.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -715.464563, east_m: 3681.978405, course_deg: 315.380819, speed_mps: 9.355744}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
