schema: pelorus.scenario/1
name: "cr_gw_193"
description: "generated CR_GW (seed 3003, index 193): CR_GW non_cooperating CPA 195 m at 713 s"
duration_s: 960
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 103.348989, speed_mps: 7.22}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.22}
    - {north_m: -2062.050927, east_m: 8689.895248, speed_mps: 7.22}
vessels:
  - name: "CR_GW 1"
    length_m: 14.8
    width_m: 4.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3084.669992, east_m: -1424.184325, course_deg: 74.715384, speed_mps: 9.604081}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
