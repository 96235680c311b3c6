schema: pelorus.scenario/1
name: "ot_ing_075"
description: "generated OT_ing (seed 2002, index 75): OT_ing non_cooperating CPA 61 m at 1145 s"
duration_s: 1390
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 14.205659, speed_mps: 7.51}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.51}
    - {north_m: 12058.532335, east_m: 3052.545026, speed_mps: 7.51}
vessels:
  - name: "OT_ing 1"
    length_m: 6.5
    width_m: 1.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5568.266071, east_m: 3801.339865, course_deg: 328.173016, speed_mps: 2.882181}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
