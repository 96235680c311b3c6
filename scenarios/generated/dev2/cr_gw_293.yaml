schema: pelorus.scenario/1
name: "cr_gw_293"
description: "generated CR_GW (seed 3003, index 293): CR_GW non_cooperating CPA 105 m at 792 s"
duration_s: 1040
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 281.930691, speed_mps: 4.19}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.19}
    - {north_m: 1314.29588, east_m: -6220.265597, speed_mps: 4.19}
vessels:
  - name: "CR_GW 1"
    length_m: 27.2
    width_m: 9.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2308.282853, east_m: -2595.440694, course_deg: 203.069165, speed_mps: 2.331081}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
