schema: pelorus.scenario/1
name: "cr_so_008"
description: "generated CR_SO (seed 1001, index 8): CR_SO colregs CPA 15.7 m at 327 s"
duration_s: 570
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 259.135635, speed_mps: 7.32}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.32}
    - {north_m: -1163.40286, east_m: -6061.766702, speed_mps: 7.32}
vessels:
  - name: "CR_SO 1"
    length_m: 8.7
    width_m: 2.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2091.487787, east_m: -829.10354, course_deg: 316.991619, speed_mps: 6.886591}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
