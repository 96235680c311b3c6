schema: pelorus.scenario/1
name: "ho_184"
description: "generated HO (seed 3003, index 184): HO non_cooperating CPA 5 m at 563 s"
duration_s: 810
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 306.71827, speed_mps: 4.21}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.21}
    - {north_m: 3234.594792, east_m: -4336.655225, speed_mps: 4.21}
vessels:
  - name: "HO 1"
    length_m: 7.8
    width_m: 1.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4585.86323, east_m: -3490.812925, course_deg: 153.255741, speed_mps: 6.29918}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
