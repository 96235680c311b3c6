schema: pelorus.scenario/1
name: "ot_en_106"
description: "generated OT_en (seed 1001, index 106): OT_en non_cooperating CPA 174.9 m at 1200 s"
duration_s: 1440
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 275.410498, speed_mps: 4.5}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.5}
    - {north_m: 799.585323, east_m: -8442.219099, speed_mps: 4.5}
vessels:
  - name: "OT_en 1"
    length_m: 9.6
    width_m: 2.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 75.672344, east_m: 4181.521636, course_deg: 271.55314, speed_mps: 7.959351}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
