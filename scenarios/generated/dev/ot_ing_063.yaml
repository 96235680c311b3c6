schema: pelorus.scenario/1
name: "ot_ing_063"
description: "generated OT_ing (seed 1001, index 63): OT_ing non_cooperating CPA 19.4 m at 1437 s"
duration_s: 1680
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 316.799711, speed_mps: 5.32}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.32}
    - {north_m: 7973.129513, east_m: -7487.342621, speed_mps: 5.32}
vessels:
  - name: "OT_ing 1"
    length_m: 15
    width_m: 3.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4692.968879, east_m: -3432.560578, course_deg: 295.55351, speed_mps: 1.401101}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
