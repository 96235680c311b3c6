schema: pelorus.scenario/1
name: "ot_ing_051"
description: "generated OT_ing (seed 2002, index 51): OT_ing non_cooperating CPA 141.2 m at 1146 s"
duration_s: 1390
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 83.68105, speed_mps: 3.33}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.33}
    - {north_m: 729.574977, east_m: 6588.42804, speed_mps: 3.33}
vessels:
  - name: "OT_ing 1"
    length_m: 7.7
    width_m: 2.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -237.427843, east_m: 2669.930805, course_deg: 65.213172, speed_mps: 1.074701}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
