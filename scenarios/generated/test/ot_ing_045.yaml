schema: pelorus.scenario/1
name: "ot_ing_045"
description: "generated OT_ing (seed 2002, index 45): OT_ing non_cooperating CPA 183.3 m at 966 s"
duration_s: 1210
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 241.185191, speed_mps: 6.64}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.64}
    - {north_m: -4836.381629, east_m: -8791.962016, speed_mps: 6.64}
vessels:
  - name: "OT_ing 1"
    length_m: 21.5
    width_m: 5.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1248.922311, east_m: -4711.394847, course_deg: 210.019618, speed_mps: 1.993984}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
