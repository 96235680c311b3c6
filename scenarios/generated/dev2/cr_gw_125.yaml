schema: pelorus.scenario/1
name: "cr_gw_125"
description: "generated CR_GW (seed 3003, index 125): CR_GW wrong_way CPA 121.8 m at 741 s"
duration_s: 990
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 72.473491, speed_mps: 4.97}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.97}
    - {north_m: 2084.02775, east_m: 6599.043903, speed_mps: 4.97}
vessels:
  - name: "CR_GW 1"
    length_m: 39.2
    width_m: 8.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1101.190196, east_m: 4352.37922, course_deg: 337.426342, speed_mps: 3.057297}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
