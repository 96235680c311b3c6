schema: pelorus.scenario/1
name: "cr_so_014"
description: "generated CR_SO (seed 1001, index 14): CR_SO colregs CPA 0.2 m at 320 s"
duration_s: 560
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 47.668618, speed_mps: 6.69}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.69}
    - {north_m: 3869.726465, east_m: 4248.097227, speed_mps: 6.69}
vessels:
  - name: "CR_SO 1"
    length_m: 21.1
    width_m: 5.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2043.048153, east_m: 1157.793026, course_deg: 144.774513, speed_mps: 2.301726}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
