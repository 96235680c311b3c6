schema: pelorus.scenario/1
name: "ho_058"
description: "generated HO (seed 3003, index 58): HO non_cooperating CPA 213 m at 756 s"
duration_s: 1000
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 246.248175, speed_mps: 5.81}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.81}
    - {north_m: -3145.679382, east_m: -7148.482442, speed_mps: 5.81}
vessels:
  - name: "HO 1"
    length_m: 8.8
    width_m: 2.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1713.407955, east_m: -6704.457985, course_deg: 86.743798, speed_mps: 3.480282}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
