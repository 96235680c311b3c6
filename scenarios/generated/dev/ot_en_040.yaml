schema: pelorus.scenario/1
name: "ot_en_040"
description: "generated OT_en (seed 1001, index 40): OT_en colregs CPA 217.8 m at 1383 s"
duration_s: 1630
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 159.659777, speed_mps: 5}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5}
    - {north_m: -9517.098227, east_m: 3528.078987, speed_mps: 5}
vessels:
  - name: "OT_en 1"
    length_m: 6.7
    width_m: 1.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 7607.089, east_m: -1637.458846, course_deg: 164.846572, speed_mps: 10.585475}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
