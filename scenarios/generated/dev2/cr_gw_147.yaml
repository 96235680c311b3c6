schema: pelorus.scenario/1
name: "cr_gw_147"
description: "generated CR_GW (seed 3003, index 147): CR_GW non_cooperating CPA 5.7 m at 695 s"
duration_s: 940
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 210.962079, speed_mps: 3.61}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.61}
    - {north_m: -4624.883598, east_m: -2774.745981, speed_mps: 3.61}
vessels:
  - name: "CR_GW 1"
    length_m: 33.9
    width_m: 9.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1150.015134, east_m: -3491.847484, course_deg: 114.323371, speed_mps: 3.47657}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
