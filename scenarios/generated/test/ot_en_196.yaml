schema: pelorus.scenario/1
name: "ot_en_196"
description: "generated OT_en (seed 2002, index 196): OT_en colregs CPA 140.6 m at 1414 s"
duration_s: 1660
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 338.974419, speed_mps: 4.75}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.75}
    - {north_m: 9226.859996, east_m: -3546.587036, speed_mps: 4.75}
vessels:
  - name: "OT_en 1"
    length_m: 6.6
    width_m: 1.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2623.504309, east_m: 3839.874016, course_deg: 325.598967, speed_mps: 7.719848}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
