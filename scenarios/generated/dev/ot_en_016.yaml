schema: pelorus.scenario/1
name: "ot_en_016"
description: "generated OT_en (seed 1001, index 16): OT_en wrong_way CPA 34.6 m at 1479 s"
duration_s: 1720
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 68.351685, speed_mps: 5.32}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.32}
    - {north_m: 4113.476856, east_m: 10363.91472, speed_mps: 5.32}
vessels:
  - name: "OT_en 1"
    length_m: 19.7
    width_m: 5.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2203.31429, east_m: -7028.633077, course_deg: 87.080287, speed_mps: 9.717285}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
