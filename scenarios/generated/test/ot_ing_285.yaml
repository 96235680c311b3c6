schema: pelorus.scenario/1
name: "ot_ing_285"
description: "generated OT_ing (seed 2002, index 285): OT_ing colregs CPA 42.9 m at 1223 s"
duration_s: 1470
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 329.637729, speed_mps: 4.01}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.01}
    - {north_m: 6811.915886, east_m: -3990.499975, speed_mps: 4.01}
vessels:
  - name: "OT_ing 1"
    length_m: 9
    width_m: 2.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2502.801834, east_m: -1100.459942, course_deg: 320.364903, speed_mps: 1.817397}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
