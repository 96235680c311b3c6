schema: pelorus.scenario/1
name: "ot_ing_237"
description: "generated OT_ing (seed 2002, index 237): OT_ing wrong_way CPA 215.4 m at 932 s"
duration_s: 1180
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 253.670853, speed_mps: 5.32}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.32}
    - {north_m: -2327.288118, east_m: -7943.70139, speed_mps: 5.32}
vessels:
  - name: "OT_ing 1"
    length_m: 8
    width_m: 2.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -510.076021, east_m: -3709.281417, course_deg: 223.207194, speed_mps: 1.617321}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
