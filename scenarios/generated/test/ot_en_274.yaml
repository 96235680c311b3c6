schema: pelorus.scenario/1
name: "ot_en_274"
description: "generated OT_en (seed 2002, index 274): OT_en wrong_way CPA 48.3 m at 1087 s"
duration_s: 1330
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 183.39371, speed_mps: 5.08}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.08}
    - {north_m: -8741.044189, east_m: -518.350693, speed_mps: 5.08}
vessels:
  - name: "OT_en 1"
    length_m: 30.7
    width_m: 8.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3907.715762, east_m: -6428.96861, course_deg: 146.837017, speed_mps: 10.308448}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
