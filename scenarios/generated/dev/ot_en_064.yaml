schema: pelorus.scenario/1
name: "ot_en_064"
description: "generated OT_en (seed 1001, index 64): OT_en non_cooperating CPA 277.2 m at 1079 s"
duration_s: 1320
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 102.247754, speed_mps: 4.43}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.43}
    - {north_m: -1664.784838, east_m: 7668.984105, speed_mps: 4.43}
vessels:
  - name: "OT_en 1"
    length_m: 17.3
    width_m: 6.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3426.387226, east_m: -4880.445467, course_deg: 116.411822, speed_mps: 9.708323}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
