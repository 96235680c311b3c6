schema: pelorus.scenario/1
name: "cr_so_026"
description: "generated CR_SO (seed 1001, index 26): CR_SO colregs CPA 176 m at 337 s"
duration_s: 580
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 271.333874, speed_mps: 4.84}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.84}
    - {north_m: 111.903884, east_m: -4805.897352, speed_mps: 4.84}
vessels:
  - name: "CR_SO 1"
    length_m: 10.7
    width_m: 3.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1198.476789, east_m: -2151.34384, course_deg: 16.984664, speed_mps: 4.288762}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
