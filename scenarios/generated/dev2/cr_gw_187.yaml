schema: pelorus.scenario/1
name: "cr_gw_187"
description: "generated CR_GW (seed 3003, index 187): CR_GW non_cooperating CPA 270.7 m at 435 s"
duration_s: 680
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 14.190041, speed_mps: 6.74}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.74}
    - {north_m: 6382.333234, east_m: 1613.798229, speed_mps: 6.74}
vessels:
  - name: "CR_GW 1"
    length_m: 31
    width_m: 6.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3054.747968, east_m: 5904.423062, course_deg: 264.93386, speed_mps: 11.660231}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
