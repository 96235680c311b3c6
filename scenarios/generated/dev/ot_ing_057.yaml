schema: pelorus.scenario/1
name: "ot_ing_057"
description: "generated OT_ing (seed 1001, index 57): OT_ing non_cooperating CPA 272.3 m at 1476 s"
duration_s: 1720
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 329.392635, speed_mps: 3.77}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.77}
    - {north_m: 7302.324438, east_m: -4319.849669, speed_mps: 3.77}
vessels:
  - name: "OT_ing 1"
    length_m: 34
    width_m: 8.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3807.306913, east_m: -1427.833965, course_deg: 313.396106, speed_mps: 1.079077}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
