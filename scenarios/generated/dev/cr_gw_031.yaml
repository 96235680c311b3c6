schema: pelorus.scenario/1
name: "cr_gw_031"
description: "generated CR_GW (seed 1001, index 31): CR_GW non_cooperating CPA 7.3 m at 836 s"
duration_s: 1080
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 128.392385, speed_mps: 3.4}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.4}
    - {north_m: -3522.559367, east_m: 4445.577523, speed_mps: 3.4}
vessels:
  - name: "CR_GW 1"
    length_m: 31.5
    width_m: 8.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2189.457276, east_m: -2281.161082, course_deg: 84.699509, speed_mps: 5.42261}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
