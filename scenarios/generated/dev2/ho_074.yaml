schema: pelorus.scenario/1
name: "ho_074"
description: "generated HO (seed 3003, index 74): HO non_cooperating CPA 107.7 m at 776 s"
duration_s: 1020
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 233.920844, speed_mps: 3.91}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.91}
    - {north_m: -3526.465241, east_m: -4839.688228, speed_mps: 3.91}
vessels:
  - name: "HO 1"
    length_m: 39.1
    width_m: 11.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2526.942682, east_m: -5560.958708, course_deg: 78.504292, speed_mps: 4.142124}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
