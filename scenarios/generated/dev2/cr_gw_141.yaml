schema: pelorus.scenario/1
name: "cr_gw_141"
description: "generated CR_GW (seed 3003, index 141): CR_GW non_cooperating CPA 6.7 m at 324 s"
duration_s: 570
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 251.650444, speed_mps: 7.55}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.55}
    - {north_m: -1984.426988, east_m: -5982.989368, speed_mps: 7.55}
vessels:
  - name: "CR_GW 1"
    length_m: 28.4
    width_m: 8.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -281.725958, east_m: -3045.336856, course_deg: 124.330099, speed_mps: 2.709084}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
