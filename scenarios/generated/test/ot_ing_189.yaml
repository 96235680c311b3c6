schema: pelorus.scenario/1
name: "ot_ing_189"
description: "generated OT_ing (seed 2002, index 189): OT_ing colregs CPA 233.2 m at 861 s"
duration_s: 1110
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 277.763265, speed_mps: 4.79}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.79}
    - {north_m: 988.369207, east_m: -7249.838062, speed_mps: 4.79}
vessels:
  - name: "OT_ing 1"
    length_m: 27.8
    width_m: 6.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 559.225345, east_m: -2661.409066, course_deg: 261.404292, speed_mps: 1.752574}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
