schema: pelorus.scenario/1
name: "cr_so_032"
description: "generated CR_SO (seed 2002, index 32): CR_SO colregs CPA 59.6 m at 434 s"
duration_s: 680
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 275.939631, speed_mps: 3.35}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.35}
    - {north_m: 442.68975, east_m: -4255.033465, speed_mps: 3.35}
vessels:
  - name: "CR_SO 1"
    length_m: 38.8
    width_m: 10.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2145.584613, east_m: -605.154657, course_deg: 338.731757, speed_mps: 5.710482}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
