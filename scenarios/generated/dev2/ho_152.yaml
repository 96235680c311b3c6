schema: pelorus.scenario/1
name: "ho_152"
description: "generated HO (seed 3003, index 152): HO non_cooperating CPA 234.6 m at 426 s"
duration_s: 670
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 191.056987, speed_mps: 7.2}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.2}
    - {north_m: -6697.325519, east_m: -1308.742487, speed_mps: 7.2}
vessels:
  - name: "HO 1"
    length_m: 22.9
    width_m: 6.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4595.112032, east_m: -323.596206, course_deg: 358.819435, speed_mps: 3.648824}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
