schema: pelorus.scenario/1
name: "ho_270"
description: "generated HO (seed 2002, index 270): HO non_cooperating CPA 123.3 m at 716 s"
duration_s: 960
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 99.158907, speed_mps: 5.83}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.83}
    - {north_m: -1209.206645, east_m: 7499.945968, speed_mps: 5.83}
vessels:
  - name: "HO 1"
    length_m: 36.5
    width_m: 8.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -846.195545, east_m: 5439.962249, course_deg: 272.567767, speed_mps: 1.87174}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
