schema: pelorus.scenario/1
name: "ot_en_130"
description: "generated OT_en (seed 2002, index 130): OT_en non_cooperating CPA 177.4 m at 977 s"
duration_s: 1220
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 9.650249, speed_mps: 5.05}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.05}
    - {north_m: 8045.516948, east_m: 1368.056301, speed_mps: 5.05}
vessels:
  - name: "OT_en 1"
    length_m: 29.1
    width_m: 7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4140.201034, east_m: 4534.92072, course_deg: 336.678423, speed_mps: 9.886828}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
