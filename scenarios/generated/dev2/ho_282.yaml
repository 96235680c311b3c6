schema: pelorus.scenario/1
name: "ho_282"
description: "generated HO (seed 3003, index 282): HO non_cooperating CPA 173 m at 347 s"
duration_s: 590
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 264.800346, speed_mps: 5.33}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.33}
    - {north_m: -466.246461, east_m: -5123.529284, speed_mps: 5.33}
vessels:
  - name: "HO 1"
    length_m: 29.7
    width_m: 8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 135.139761, east_m: -2418.775768, course_deg: 102.746093, speed_mps: 1.694688}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
