schema: pelorus.scenario/1
name: "cr_so_110"
description: "generated CR_SO (seed 2002, index 110): CR_SO colregs CPA 192.5 m at 815 s"
duration_s: 1060
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 146.092311, speed_mps: 3.11}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.11}
    - {north_m: -4395.846573, east_m: 2954.742707, speed_mps: 3.11}
vessels:
  - name: "CR_SO 1"
    length_m: 13.9
    width_m: 3.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2946.716089, east_m: 4913.782961, course_deg: 286.480726, speed_mps: 4.343342}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
