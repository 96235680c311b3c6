schema: pelorus.scenario/1
name: "cr_gw_289"
description: "generated CR_GW (seed 2002, index 289): CR_GW non_cooperating CPA 14.5 m at 844 s"
duration_s: 1090
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 324.338726, speed_mps: 6.75}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.75}
    - {north_m: 7602.760616, east_m: -5455.349418, speed_mps: 6.75}
vessels:
  - name: "CR_GW 1"
    length_m: 38
    width_m: 13.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 6658.877097, east_m: 3534.333412, course_deg: 253.608346, speed_mps: 8.480394}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
