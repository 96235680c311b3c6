schema: pelorus.scenario/1
name: "ot_ing_039"
description: "generated OT_ing (seed 1001, index 39): OT_ing non_cooperating CPA 97.6 m at 455 s"
duration_s: 700
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 279.249256, speed_mps: 7.39}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.39}
    - {north_m: 1152.914513, east_m: -7079.739905, speed_mps: 7.39}
vessels:
  - name: "OT_ing 1"
    length_m: 25.6
    width_m: 5.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -178.256331, east_m: -2765.885087, course_deg: 325.30946, speed_mps: 2.180175}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
