schema: pelorus.scenario/1
name: "ot_ing_153"
description: "generated OT_ing (seed 2002, index 153): OT_ing colregs CPA 118.2 m at 1174 s"
duration_s: 1420
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 170.990459, speed_mps: 7.34}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.34}
    - {north_m: -12269.530938, east_m: 1945.397235, speed_mps: 7.34}
vessels:
  - name: "OT_ing 1"
    length_m: 14.1
    width_m: 3.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3378.225349, east_m: 2703.887923, course_deg: 193.969394, speed_mps: 4.443553}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
