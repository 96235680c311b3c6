schema: pelorus.scenario/1
name: "ot_en_034"
description: "generated OT_en (seed 2002, index 34): OT_en colregs CPA 203.9 m at 1370 s"
duration_s: 1620
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 173.714303, speed_mps: 5.56}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.56}
    - {north_m: -10941.028222, east_m: 1205.136213, speed_mps: 5.56}
vessels:
  - name: "OT_en 1"
    length_m: 22.2
    width_m: 4.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5376.622867, east_m: 5648.768675, course_deg: 199.632554, speed_mps: 10.145862}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
