schema: pelorus.scenario/1
name: "ot_en_070"
description: "generated OT_en (seed 2002, index 70): OT_en colregs CPA 123.3 m at 1341 s"
duration_s: 1590
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 110.75959, speed_mps: 6.06}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.06}
    - {north_m: -4124.13913, east_m: 10879.982059, speed_mps: 6.06}
vessels:
  - name: "OT_en 1"
    length_m: 12.5
    width_m: 3.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2973.011195, east_m: -4006.595823, course_deg: 90.042423, speed_mps: 8.706749}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
