schema: pelorus.scenario/1
name: "ot_en_298"
description: "generated OT_en (seed 2002, index 298): OT_en colregs CPA 149.1 m at 543 s"
duration_s: 790
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 193.191856, speed_mps: 5.6}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.6}
    - {north_m: -6254.479308, east_m: -1466.037036, speed_mps: 5.6}
vessels:
  - name: "OT_en 1"
    length_m: 30.6
    width_m: 7.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3714.167621, east_m: 1548.794554, course_deg: 197.362681, speed_mps: 12.986393}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
