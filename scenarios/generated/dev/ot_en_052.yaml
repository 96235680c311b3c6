schema: pelorus.scenario/1
name: "ot_en_052"
description: "generated OT_en (seed 1001, index 52): OT_en non_cooperating CPA 103 m at 949 s"
duration_s: 1190
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 221.99133, speed_mps: 5.13}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.13}
    - {north_m: -6023.786458, east_m: -5422.191328, speed_mps: 5.13}
vessels:
  - name: "OT_en 1"
    length_m: 17
    width_m: 5.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1202.939632, east_m: 3132.349586, course_deg: 233.6695, speed_mps: 8.40318}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
