schema: pelorus.scenario/1
name: "ot_ing_003"
description: "generated OT_ing (seed 1001, index 3): OT_ing non_cooperating CPA 62.1 m at 1282 s"
duration_s: 1530
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 99.251984, speed_mps: 3.23}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.23}
    - {north_m: -1116.096063, east_m: 6851.591435, speed_mps: 3.23}
vessels:
  - name: "OT_ing 1"
    length_m: 11.6
    width_m: 3.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1146.436039, east_m: 2931.78081, course_deg: 65.46612, speed_mps: 1.01084}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
