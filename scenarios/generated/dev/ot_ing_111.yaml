schema: pelorus.scenario/1
name: "ot_ing_111"
description: "generated OT_ing (seed 1001, index 111): OT_ing colregs CPA 202.5 m at 1476 s"
duration_s: 1720
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 324.661443, speed_mps: 3.48}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.48}
    - {north_m: 6514.241492, east_m: -4618.924674, speed_mps: 3.48}
vessels:
  - name: "OT_ing 1"
    length_m: 15.1
    width_m: 3.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2130.885945, east_m: -1933.610259, course_deg: 337.860016, speed_mps: 1.613147}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
