schema: pelorus.scenario/1
name: "cr_so_236"
description: "generated CR_SO (seed 2002, index 236): CR_SO colregs CPA 202.4 m at 782 s"
duration_s: 1030
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 164.420514, speed_mps: 4.64}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.64}
    - {north_m: -6530.123974, east_m: 1820.723353, speed_mps: 4.64}
vessels:
  - name: "CR_SO 1"
    length_m: 39.3
    width_m: 8.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2963.64371, east_m: 4214.320773, course_deg: 258.139967, speed_mps: 4.373895}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
