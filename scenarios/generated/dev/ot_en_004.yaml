schema: pelorus.scenario/1
name: "ot_en_004"
description: "generated OT_en (seed 1001, index 4): OT_en non_cooperating CPA 124.4 m at 364 s"
duration_s: 610
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 188.83622, speed_mps: 6.91}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.91}
    - {north_m: -6141.335924, east_m: -954.704708, speed_mps: 6.91}
vessels:
  - name: "OT_en 1"
    length_m: 31.9
    width_m: 7.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 702.69648, east_m: 2571.869956, course_deg: 224.24733, speed_mps: 11.763328}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
