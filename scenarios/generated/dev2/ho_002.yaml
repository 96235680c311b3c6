schema: pelorus.scenario/1
name: "ho_002"
description: "generated HO (seed 3003, index 2): HO non_cooperating CPA 245.3 m at 370 s"
duration_s: 610
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 103.271703, speed_mps: 3.7}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.7}
    - {north_m: -977.275556, east_m: 4143.305623, speed_mps: 3.7}
vessels:
  - name: "HO 1"
    length_m: 26.4
    width_m: 7.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -410.517735, east_m: 2046.958243, course_deg: 297.281835, speed_mps: 1.94376}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
