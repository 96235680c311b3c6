schema: pelorus.scenario/1
name: "cr_so_278"
description: "generated CR_SO (seed 2002, index 278): CR_SO colregs CPA 133.2 m at 672 s"
duration_s: 920
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 249.415017, speed_mps: 5.48}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.48}
    - {north_m: -2475.800447, east_m: -6592.00597, speed_mps: 5.48}
vessels:
  - name: "CR_SO 1"
    length_m: 13.5
    width_m: 3.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4515.463932, east_m: -3999.040691, course_deg: 7.741527, speed_mps: 4.965032}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
