schema: pelorus.scenario/1
name: "cr_so_224"
description: "generated CR_SO (seed 2002, index 224): CR_SO colregs CPA 133.9 m at 859 s"
duration_s: 1100
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 175.137053, speed_mps: 6.73}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.73}
    - {north_m: -9369.152266, east_m: 797.116564, speed_mps: 6.73}
vessels:
  - name: "CR_SO 1"
    length_m: 12.4
    width_m: 3.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1290.757374, east_m: 4824.905241, course_deg: 224.711452, speed_mps: 7.111028}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
