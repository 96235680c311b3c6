schema: pelorus.scenario/1
name: "ot_ing_213"
description: "generated OT_ing (seed 2002, index 213): OT_ing non_cooperating CPA 191.7 m at 1366 s"
duration_s: 1610
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 328.546044, speed_mps: 3.59}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.59}
    - {north_m: 6636.719758, east_m: -4059.654525, speed_mps: 3.59}
vessels:
  - name: "OT_ing 1"
    length_m: 15.9
    width_m: 3.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1528.744324, east_m: -2757.287587, course_deg: 5.659197, speed_mps: 2.080409}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
