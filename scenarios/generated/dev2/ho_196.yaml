schema: pelorus.scenario/1
name: "ho_196"
description: "generated HO (seed 3003, index 196): HO non_cooperating CPA 232.6 m at 430 s"
duration_s: 670
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 123.86109, speed_mps: 3.02}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.02}
    - {north_m: -2241.763274, east_m: 3340.99461, speed_mps: 3.02}
vessels:
  - name: "HO 1"
    length_m: 38.8
    width_m: 8.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1600.398962, east_m: 1961.245263, course_deg: 304.031499, speed_mps: 2.845866}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
