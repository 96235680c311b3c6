schema: pelorus.scenario/1
name: "ot_ing_075"
description: "generated OT_ing (seed 1001, index 75): OT_ing colregs CPA 59 m at 1451 s"
duration_s: 1700
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 43.687753, speed_mps: 5.59}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.59}
    - {north_m: 8317.989614, east_m: 7945.44258, speed_mps: 5.59}
vessels:
  - name: "OT_ing 1"
    length_m: 36.6
    width_m: 8.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4835.192207, east_m: 2465.696584, course_deg: 72.512249, speed_mps: 2.305262}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
