schema: pelorus.scenario/1
name: "ho_094"
description: "generated HO (seed 3003, index 94): HO wrong_way CPA 58.9 m at 678 s"
duration_s: 920
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 287.267518, speed_mps: 5.11}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.11}
    - {north_m: 1989.141039, east_m: -6399.171772, speed_mps: 5.11}
vessels:
  - name: "HO 1"
    length_m: 18.3
    width_m: 3.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 889.394115, east_m: -4360.653153, course_deg: 85.488125, speed_mps: 1.535084}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
