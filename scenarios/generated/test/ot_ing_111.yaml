schema: pelorus.scenario/1
name: "ot_ing_111"
description: "generated OT_ing (seed 2002, index 111): OT_ing non_cooperating CPA 126.1 m at 1061 s"
duration_s: 1310
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 341.909773, speed_mps: 5.28}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.28}
    - {north_m: 8476.031064, east_m: -2768.793896, speed_mps: 5.28}
vessels:
  - name: "OT_ing 1"
    length_m: 21.5
    width_m: 6.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4039.871756, east_m: -2565.628527, course_deg: 30.477737, speed_mps: 1.33438}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
