schema: pelorus.scenario/1
name: "ot_en_280"
description: "generated OT_en (seed 2002, index 280): OT_en colregs CPA 179.7 m at 1416 s"
duration_s: 1660
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 60.075079, speed_mps: 4.61}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.61}
    - {north_m: 4815.341876, east_m: 8365.713919, speed_mps: 4.61}
vessels:
  - name: "OT_en 1"
    length_m: 37.3
    width_m: 9.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4097.650893, east_m: -6627.52923, course_deg: 59.813188, speed_mps: 10.111488}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
