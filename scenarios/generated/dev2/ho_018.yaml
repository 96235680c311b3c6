schema: pelorus.scenario/1
name: "ho_018"
description: "generated HO (seed 3003, index 18): HO wrong_way CPA 149 m at 339 s"
duration_s: 580
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 70.270126, speed_mps: 6.31}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.31}
    - {north_m: 1910.669809, east_m: 5327.539481, speed_mps: 6.31}
vessels:
  - name: "HO 1"
    length_m: 8.2
    width_m: 2.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1053.857855, east_m: 3951.435846, course_deg: 255.941108, speed_mps: 5.767515}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
