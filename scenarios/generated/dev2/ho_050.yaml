schema: pelorus.scenario/1
name: "ho_050"
description: "generated HO (seed 3003, index 50): HO non_cooperating CPA 14.8 m at 404 s"
duration_s: 650
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 346.018166, speed_mps: 5.94}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.94}
    - {north_m: 5687.352516, east_m: -1416.101112, speed_mps: 5.94}
vessels:
  - name: "HO 1"
    length_m: 16.7
    width_m: 4.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3862.738873, east_m: -1568.81887, course_deg: 146.708065, speed_mps: 4.514203}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
