schema: pelorus.scenario/1
name: "ot_en_112"
description: "generated OT_en (seed 1001, index 112): OT_en non_cooperating CPA 223 m at 1415 s"
duration_s: 1660
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 42.112079, speed_mps: 5.2}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.2}
    - {north_m: 7887.184211, east_m: 7129.638787, speed_mps: 5.2}
vessels:
  - name: "OT_en 1"
    length_m: 34
    width_m: 9.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3685.169239, east_m: -5405.480581, course_deg: 49.427761, speed_mps: 9.72931}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
