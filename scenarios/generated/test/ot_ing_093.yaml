schema: pelorus.scenario/1
name: "ot_ing_093"
description: "generated OT_ing (seed 2002, index 93): OT_ing non_cooperating CPA 98.8 m at 867 s"
duration_s: 1110
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 216.22281, speed_mps: 6.35}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.35}
    - {north_m: -7299.652283, east_m: -5347.001852, speed_mps: 6.35}
vessels:
  - name: "OT_ing 1"
    length_m: 28.4
    width_m: 7.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2632.035901, east_m: -3548.298477, course_deg: 172.302614, speed_mps: 2.015434}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
