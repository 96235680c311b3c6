schema: pelorus.scenario/1
name: "ho_298"
description: "generated HO (seed 3003, index 298): HO non_cooperating CPA 227.9 m at 791 s"
duration_s: 1040
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 310.513117, speed_mps: 3.29}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.29}
    - {north_m: 3521.99129, east_m: -4121.810756, speed_mps: 3.29}
vessels:
  - name: "HO 1"
    length_m: 23.4
    width_m: 5.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4211.9106, east_m: -4376.67498, course_deg: 140.184184, speed_mps: 4.406085}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
