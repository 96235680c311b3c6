schema: pelorus.scenario/1
name: "cr_gw_077"
description: "generated CR_GW (seed 3003, index 77): CR_GW non_cooperating CPA 114 m at 648 s"
duration_s: 890
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 295.985798, speed_mps: 4.97}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.97}
    - {north_m: 2814.358311, east_m: -5773.921561, speed_mps: 4.97}
vessels:
  - name: "CR_GW 1"
    length_m: 20.6
    width_m: 5.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4639.936339, east_m: -1505.008721, course_deg: 201.875648, speed_mps: 5.309244}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
