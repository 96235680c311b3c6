schema: pelorus.scenario/1
name: "ot_ing_117"
description: "generated OT_ing (seed 2002, index 117): OT_ing colregs CPA 81.9 m at 1215 s"
duration_s: 1460
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 281.699483, speed_mps: 5.82}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.82}
    - {north_m: 2128.606046, east_m: -10279.116895, speed_mps: 5.82}
vessels:
  - name: "OT_ing 1"
    length_m: 13
    width_m: 3.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -347.17786, east_m: -5844.942607, course_deg: 329.718124, speed_mps: 1.775202}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
