schema: pelorus.scenario/1
name: "ot_ing_231"
description: "generated OT_ing (seed 2002, index 231): OT_ing non_cooperating CPA 213.1 m at 1026 s"
duration_s: 1270
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 118.861455, speed_mps: 5.12}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.12}
    - {north_m: -4104.051626, east_m: 7446.312242, speed_mps: 5.12}
vessels:
  - name: "OT_ing 1"
    length_m: 36.6
    width_m: 7.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -939.276336, east_m: 3742.929175, course_deg: 155.660027, speed_mps: 1.931407}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
