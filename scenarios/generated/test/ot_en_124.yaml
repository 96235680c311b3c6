schema: pelorus.scenario/1
name: "ot_en_124"
description: "generated OT_en (seed 2002, index 124): OT_en colregs CPA 262.1 m at 1270 s"
duration_s: 1520
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 169.291884, speed_mps: 4.14}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.14}
    - {north_m: -8148.393208, east_m: 1540.850402, speed_mps: 4.14}
vessels:
  - name: "OT_en 1"
    length_m: 14.7
    width_m: 4.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5251.588991, east_m: 1790.6806, course_deg: 183.063686, speed_mps: 8.27054}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
