schema: pelorus.scenario/1
name: "ot_en_178"
description: "generated OT_en (seed 2002, index 178): OT_en wrong_way CPA 11.6 m at 330 s"
duration_s: 580
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 157.553629, speed_mps: 6.84}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.84}
    - {north_m: -5515.10894, east_m: 2278.387417, speed_mps: 6.84}
vessels:
  - name: "OT_en 1"
    length_m: 24.8
    width_m: 6.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1819.647475, east_m: -1434.932431, course_deg: 149.69399, speed_mps: 13.725304}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
