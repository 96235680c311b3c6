schema: pelorus.scenario/1
name: "ot_ing_033"
description: "generated OT_ing (seed 2002, index 33): OT_ing non_cooperating CPA 52 m at 1405 s"
duration_s: 1650
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 21.285851, speed_mps: 4.66}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.66}
    - {north_m: 9028.025174, east_m: 3517.311823, speed_mps: 4.66}
vessels:
  - name: "OT_ing 1"
    length_m: 34.9
    width_m: 8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4738.249662, east_m: 561.456028, course_deg: 52.165169, speed_mps: 1.589566}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
