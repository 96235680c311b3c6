schema: pelorus.scenario/1
name: "cr_so_170"
description: "generated CR_SO (seed 2002, index 170): CR_SO colregs CPA 274.7 m at 324 s"
duration_s: 570
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 334.96071, speed_mps: 5.08}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.08}
    - {north_m: 4435.500573, east_m: -2072.012072, speed_mps: 5.08}
vessels:
  - name: "CR_SO 1"
    length_m: 11.7
    width_m: 3.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2026.501835, east_m: -2442.459804, course_deg: 115.191563, speed_mps: 5.294574}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
