schema: pelorus.scenario/1
name: "ot_ing_021"
description: "generated OT_ing (seed 2002, index 21): OT_ing non_cooperating CPA 44.9 m at 859 s"
duration_s: 1100
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 89.088525, speed_mps: 4.99}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.99}
    - {north_m: 119.13181, east_m: 7488.052391, speed_mps: 4.99}
vessels:
  - name: "OT_ing 1"
    length_m: 31.5
    width_m: 7.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -149.645904, east_m: 2482.222441, course_deg: 84.518117, speed_mps: 2.107783}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
