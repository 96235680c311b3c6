schema: pelorus.scenario/1
name: "ot_ing_207"
description: "generated OT_ing (seed 2002, index 207): OT_ing non_cooperating CPA 32.8 m at 1108 s"
duration_s: 1350
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 107.997159, speed_mps: 4.41}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.41}
    - {north_m: -2457.391583, east_m: 7564.349863, speed_mps: 4.41}
vessels:
  - name: "OT_ing 1"
    length_m: 34.3
    width_m: 10.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2105.552118, east_m: 1932.621804, course_deg: 77.287862, speed_mps: 2.534042}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
