schema: pelorus.scenario/1
name: "cr_gw_211"
description: "generated CR_GW (seed 3003, index 211): CR_GW non_cooperating CPA 21.1 m at 742 s"
duration_s: 990
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 258.506509, speed_mps: 4.22}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.22}
    - {north_m: -1230.967462, east_m: -6053.918727, speed_mps: 4.22}
vessels:
  - name: "CR_GW 1"
    length_m: 38.7
    width_m: 9.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1506.447077, east_m: -3176.856925, course_deg: 176.804982, speed_mps: 2.850159}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
