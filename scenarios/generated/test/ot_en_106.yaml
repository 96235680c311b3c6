schema: pelorus.scenario/1
name: "ot_en_106"
description: "generated OT_en (seed 2002, index 106): OT_en wrong_way CPA 205.9 m at 1383 s"
duration_s: 1630
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 225.226794, speed_mps: 6.47}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.47}
    - {north_m: -8836.24716, east_m: -8906.478616, speed_mps: 6.47}
vessels:
  - name: "OT_en 1"
    length_m: 33.5
    width_m: 8.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 7334.83396, east_m: -1096.628777, course_deg: 201.788714, speed_mps: 10.636481}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
