schema: pelorus.scenario/1
name: "cr_so_188"
description: "generated CR_SO (seed 2002, index 188): CR_SO colregs CPA 219.1 m at 338 s"
duration_s: 580
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 176.695332, speed_mps: 3.51}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.51}
    - {north_m: -4029.088963, east_m: 232.645158, speed_mps: 3.51}
vessels:
  - name: "CR_SO 1"
    length_m: 37.6
    width_m: 8.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -629.194045, east_m: 1994.886097, course_deg: 259.067496, speed_mps: 5.537123}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
