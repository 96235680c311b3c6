schema: pelorus.scenario/1
name: "ho_244"
description: "generated HO (seed 3003, index 244): HO wrong_way CPA 111.1 m at 474 s"
duration_s: 720
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 266.0268, speed_mps: 7.08}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.08}
    - {north_m: -491.791645, east_m: -7080.541416, speed_mps: 7.08}
vessels:
  - name: "HO 1"
    length_m: 28.9
    width_m: 10
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 737.610073, east_m: -6096.820039, course_deg: 111.538176, speed_mps: 6.21154}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
