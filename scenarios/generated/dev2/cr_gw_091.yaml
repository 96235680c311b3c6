schema: pelorus.scenario/1
name: "cr_gw_091"
description: "generated CR_GW (seed 3003, index 91): CR_GW non_cooperating CPA 153.1 m at 658 s"
duration_s: 900
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 92.136422, speed_mps: 5.81}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.81}
    - {north_m: -269.489581, east_m: 7223.975108, speed_mps: 5.81}
vessels:
  - name: "CR_GW 1"
    length_m: 19.5
    width_m: 4.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1706.019549, east_m: 4028.961262, course_deg: 355.171743, speed_mps: 2.596167}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
