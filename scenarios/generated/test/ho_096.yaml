schema: pelorus.scenario/1
name: "ho_096"
description: "generated HO (seed 2002, index 96): HO non_cooperating CPA 175.7 m at 468 s"
duration_s: 710
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 25.253896, speed_mps: 7}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7}
    - {north_m: 6303.850169, east_m: 2973.612794, speed_mps: 7}
vessels:
  - name: "HO 1"
    length_m: 12
    width_m: 4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5961.767769, east_m: 4807.317529, course_deg: 230.830534, speed_mps: 9.780193}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
