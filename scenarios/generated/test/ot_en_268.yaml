schema: pelorus.scenario/1
name: "ot_en_268"
description: "generated OT_en (seed 2002, index 268): OT_en colregs CPA 199.8 m at 629 s"
duration_s: 870
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 209.141125, speed_mps: 3.8}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.8}
    - {north_m: -4634.382046, east_m: -2583.822567, speed_mps: 3.8}
vessels:
  - name: "OT_en 1"
    length_m: 11.5
    width_m: 3.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1506.069672, east_m: 2294.058215, course_deg: 226.124208, speed_mps: 7.845164}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
