schema: pelorus.scenario/1
name: "ho_220"
description: "generated HO (seed 3003, index 220): HO non_cooperating CPA 270.8 m at 526 s"
duration_s: 770
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 269.834902, speed_mps: 3.87}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.87}
    - {north_m: -14.349598, east_m: -4979.879326, speed_mps: 3.87}
vessels:
  - name: "HO 1"
    length_m: 9.8
    width_m: 2.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 90.668667, east_m: -3940.128658, course_deg: 84.744144, speed_mps: 3.607448}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
