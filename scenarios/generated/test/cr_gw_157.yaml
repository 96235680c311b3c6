schema: pelorus.scenario/1
name: "cr_gw_157"
description: "generated CR_GW (seed 2002, index 157): CR_GW colregs CPA 202.8 m at 309 s"
duration_s: 550
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 275.239011, speed_mps: 4.26}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.26}
    - {north_m: 396.562064, east_m: -4324.856937, speed_mps: 4.26}
vessels:
  - name: "CR_GW 1"
    length_m: 38.3
    width_m: 11.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2377.866925, east_m: -1360.101175, course_deg: 183.307777, speed_mps: 7.591117}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
