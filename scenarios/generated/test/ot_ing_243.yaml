schema: pelorus.scenario/1
name: "ot_ing_243"
description: "generated OT_ing (seed 2002, index 243): OT_ing non_cooperating CPA 21.5 m at 1091 s"
duration_s: 1340
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 356.016654, speed_mps: 3.81}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.81}
    - {north_m: 7088.235375, east_m: -493.58731, speed_mps: 3.81}
vessels:
  - name: "OT_ing 1"
    length_m: 35.8
    width_m: 8.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3166.370711, east_m: 600.384419, course_deg: 318.390832, speed_mps: 1.197898}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
