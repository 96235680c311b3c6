schema: pelorus.scenario/1
name: "ot_ing_081"
description: "generated OT_ing (seed 2002, index 81): OT_ing non_cooperating CPA 77.6 m at 1224 s"
duration_s: 1470
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 6.881059, speed_mps: 6.72}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.72}
    - {north_m: 11792.839907, east_m: 1423.13509, speed_mps: 6.72}
vessels:
  - name: "OT_ing 1"
    length_m: 11.7
    width_m: 3.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 7367.394791, east_m: -108.268541, course_deg: 51.937367, speed_mps: 1.054372}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
