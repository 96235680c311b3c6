schema: pelorus.scenario/1
name: "ot_en_226"
description: "generated OT_en (seed 2002, index 226): OT_en colregs CPA 149.2 m at 833 s"
duration_s: 1080
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 286.082171, speed_mps: 7.77}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.77}
    - {north_m: 2878.636063, east_m: -9984.928892, speed_mps: 7.77}
vessels:
  - name: "OT_en 1"
    length_m: 7.5
    width_m: 1.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3150.349131, east_m: 413.351281, course_deg: 307.382549, speed_mps: 9.795512}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
