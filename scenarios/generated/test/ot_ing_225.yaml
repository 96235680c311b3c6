schema: pelorus.scenario/1
name: "ot_ing_225"
description: "generated OT_ing (seed 2002, index 225): OT_ing non_cooperating CPA 195.7 m at 560 s"
duration_s: 810
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 136.428666, speed_mps: 5.73}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.73}
    - {north_m: -4811.733444, east_m: 4577.56343, speed_mps: 5.73}
vessels:
  - name: "OT_ing 1"
    length_m: 16.5
    width_m: 4.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1585.570431, east_m: 1759.043835, course_deg: 135.475522, speed_mps: 1.516161}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
