schema: pelorus.scenario/1
name: "ho_092"
description: "generated HO (seed 3003, index 92): HO non_cooperating CPA 17.5 m at 664 s"
duration_s: 910
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 48.028587, speed_mps: 4.05}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.05}
    - {north_m: 3802.233537, east_m: 4227.047478, speed_mps: 4.05}
vessels:
  - name: "HO 1"
    length_m: 35.6
    width_m: 12.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3386.569211, east_m: 3892.510299, course_deg: 229.602888, speed_mps: 3.716828}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
