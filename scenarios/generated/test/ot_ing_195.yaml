schema: pelorus.scenario/1
name: "ot_ing_195"
description: "generated OT_ing (seed 2002, index 195): OT_ing non_cooperating CPA 101.1 m at 554 s"
duration_s: 800
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 323.27898, speed_mps: 5.2}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.2}
    - {north_m: 4937.587037, east_m: -3683.182625, speed_mps: 5.2}
vessels:
  - name: "OT_ing 1"
    length_m: 27.4
    width_m: 6.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1564.187271, east_m: -1426.155089, course_deg: 344.55917, speed_mps: 1.530626}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
