schema: pelorus.scenario/1
name: "cr_so_182"
description: "generated CR_SO (seed 2002, index 182): CR_SO wrong_way CPA 268.6 m at 402 s"
duration_s: 650
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 128.731488, speed_mps: 5.84}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.84}
    - {north_m: -3626.391801, east_m: 4521.382367, speed_mps: 5.84}
vessels:
  - name: "CR_SO 1"
    length_m: 8.7
    width_m: 2.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 723.162506, east_m: 3226.922053, course_deg: 216.610352, speed_mps: 5.967655}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
