schema: pelorus.scenario/1
name: "ot_ing_261"
description: "generated OT_ing (seed 2002, index 261): OT_ing colregs CPA 157.6 m at 1071 s"
duration_s: 1320
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 88.966899, speed_mps: 5.04}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.04}
    - {north_m: 156.010322, east_m: 8651.39345, speed_mps: 5.04}
vessels:
  - name: "OT_ing 1"
    length_m: 26.8
    width_m: 7.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -175.112772, east_m: 3242.691277, course_deg: 78.813431, speed_mps: 2.065866}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
