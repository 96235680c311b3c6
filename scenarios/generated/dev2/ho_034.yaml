schema: pelorus.scenario/1
name: "ho_034"
description: "generated HO (seed 3003, index 34): HO non_cooperating CPA 185.6 m at 762 s"
duration_s: 1010
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 102.804055, speed_mps: 5.62}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.62}
    - {north_m: -1701.180387, east_m: 7485.321084, speed_mps: 5.62}
vessels:
  - name: "HO 1"
    length_m: 6.7
    width_m: 2.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1885.004166, east_m: 7196.113616, course_deg: 283.853777, speed_mps: 4.13425}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
