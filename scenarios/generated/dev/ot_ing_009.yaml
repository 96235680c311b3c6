schema: pelorus.scenario/1
name: "ot_ing_009"
description: "generated OT_ing (seed 1001, index 9): OT_ing non_cooperating CPA 273.4 m at 1146 s"
duration_s: 1390
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 144.876358, speed_mps: 6.99}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.99}
    - {north_m: -9582.743318, east_m: 6740.773673, speed_mps: 6.99}
vessels:
  - name: "OT_ing 1"
    length_m: 34.5
    width_m: 7.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4568.033656, east_m: 3775.868423, course_deg: 149.970208, speed_mps: 1.83584}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
