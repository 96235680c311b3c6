schema: pelorus.scenario/1
name: "cr_gw_261"
description: "generated CR_GW (seed 3003, index 261): CR_GW non_cooperating CPA 79.3 m at 472 s"
duration_s: 720
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 94.248357, speed_mps: 6.9}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.9}
    - {north_m: -516.188697, east_m: 6948.854095, speed_mps: 6.9}
vessels:
  - name: "CR_GW 1"
    length_m: 19.4
    width_m: 4.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3255.014076, east_m: 4063.89138, course_deg: 343.699931, speed_mps: 6.510339}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
