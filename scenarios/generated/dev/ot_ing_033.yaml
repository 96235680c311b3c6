schema: pelorus.scenario/1
name: "ot_ing_033"
description: "generated OT_ing (seed 1001, index 33): OT_ing colregs CPA 211.2 m at 713 s"
duration_s: 960
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 139.841065, speed_mps: 7.08}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.08}
    - {north_m: -6723.028681, east_m: 5673.145124, speed_mps: 7.08}
vessels:
  - name: "OT_ing 1"
    length_m: 22.1
    width_m: 6.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2289.195883, east_m: 2966.526018, course_deg: 163.152596, speed_mps: 2.064002}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
