schema: pelorus.scenario/1
name: "cr_so_044"
description: "generated CR_SO (seed 2002, index 44): CR_SO colregs CPA 231 m at 719 s"
duration_s: 960
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 225.80488, speed_mps: 4.66}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.66}
    - {north_m: -4512.772744, east_m: -4641.376856, speed_mps: 4.66}
vessels:
  - name: "CR_SO 1"
    length_m: 25.8
    width_m: 8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -6885.567698, east_m: -2404.39958, course_deg: 357.311524, speed_mps: 6.436473}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
