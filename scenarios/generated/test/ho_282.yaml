schema: pelorus.scenario/1
name: "ho_282"
description: "generated HO (seed 2002, index 282): HO non_cooperating CPA 11.5 m at 342 s"
duration_s: 590
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 359.581577, speed_mps: 3.05}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.05}
    - {north_m: 3799.398684, east_m: -27.746954, speed_mps: 3.05}
vessels:
  - name: "HO 1"
    length_m: 23.9
    width_m: 5.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2494.727901, east_m: -658.372828, course_deg: 156.277558, speed_mps: 4.65276}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
