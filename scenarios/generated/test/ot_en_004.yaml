schema: pelorus.scenario/1
name: "ot_en_004"
description: "generated OT_en (seed 2002, index 4): OT_en colregs CPA 83.9 m at 1036 s"
duration_s: 1280
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 184.781026, speed_mps: 4.06}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.06}
    - {north_m: -7171.758841, east_m: -599.837784, speed_mps: 4.06}
vessels:
  - name: "OT_en 1"
    length_m: 38.5
    width_m: 9.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5168.668145, east_m: -2221.857763, course_deg: 169.189624, speed_mps: 9.22848}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
