schema: pelorus.scenario/1
name: "cr_gw_281"
description: "generated CR_GW (seed 3003, index 281): CR_GW non_cooperating CPA 211.4 m at 406 s"
duration_s: 650
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 117.844911, speed_mps: 7.81}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.81}
    - {north_m: -3305.290746, east_m: 6257.148339, speed_mps: 7.81}
vessels:
  - name: "CR_GW 1"
    length_m: 34.1
    width_m: 8.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3625.763534, east_m: 1843.910473, course_deg: 27.366305, speed_mps: 6.18175}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
