schema: pelorus.scenario/1
name: "ot_ing_267"
description: "generated OT_ing (seed 2002, index 267): OT_ing colregs CPA 42.7 m at 958 s"
duration_s: 1200
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 332.889287, speed_mps: 3.76}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.76}
    - {north_m: 5796.511038, east_m: -2967.592254, speed_mps: 3.76}
vessels:
  - name: "OT_ing 1"
    length_m: 34.7
    width_m: 7.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2881.702466, east_m: -502.428685, course_deg: 286.929622, speed_mps: 1.19739}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
