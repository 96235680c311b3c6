schema: pelorus.scenario/1
name: "cr_gw_003"
description: "generated CR_GW (seed 3003, index 3): CR_GW wrong_way CPA 191.3 m at 336 s"
duration_s: 580
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 2.775152, speed_mps: 4.98}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.98}
    - {north_m: 4882.667026, east_m: 236.679688, speed_mps: 4.98}
vessels:
  - name: "CR_GW 1"
    length_m: 37
    width_m: 11.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2164.768297, east_m: 1904.926917, course_deg: 259.707241, speed_mps: 5.917152}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
