schema: pelorus.scenario/1
name: "ho_104"
description: "generated HO (seed 3003, index 104): HO non_cooperating CPA 46.4 m at 793 s"
duration_s: 1040
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 112.484277, speed_mps: 3.49}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.49}
    - {north_m: -2152.927267, east_m: 5201.663228, speed_mps: 3.49}
vessels:
  - name: "HO 1"
    length_m: 25.5
    width_m: 5.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2577.960232, east_m: 4109.493619, course_deg: 313.188356, speed_mps: 2.727602}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
