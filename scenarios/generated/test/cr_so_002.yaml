schema: pelorus.scenario/1
name: "cr_so_002"
description: "generated CR_SO (seed 2002, index 2): CR_SO colregs CPA 179.6 m at 300 s"
duration_s: 550
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 210.856566, speed_mps: 4.37}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.37}
    - {north_m: -3780.201999, east_m: -2258.513913, speed_mps: 4.37}
vessels:
  - name: "CR_SO 1"
    length_m: 32.5
    width_m: 8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2591.271444, east_m: -382.366467, course_deg: 355.368592, speed_mps: 4.762276}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
