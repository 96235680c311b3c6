schema: pelorus.scenario/1
name: "cr_so_158"
description: "generated CR_SO (seed 2002, index 158): CR_SO wrong_way CPA 243.2 m at 343 s"
duration_s: 590
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 6.567659, speed_mps: 7.7}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.7}
    - {north_m: 6500.061459, east_m: 748.364905, speed_mps: 7.7}
vessels:
  - name: "CR_SO 1"
    length_m: 34.2
    width_m: 9.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4264.593806, east_m: -2135.471106, course_deg: 128.131563, speed_mps: 8.209081}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
