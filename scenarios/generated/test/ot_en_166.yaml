schema: pelorus.scenario/1
name: "ot_en_166"
description: "generated OT_en (seed 2002, index 166): OT_en non_cooperating CPA 55.7 m at 376 s"
duration_s: 620
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 355.639623, speed_mps: 6.38}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.38}
    - {north_m: 5938.361927, east_m: -452.801267, speed_mps: 6.38}
vessels:
  - name: "OT_en 1"
    length_m: 36
    width_m: 10.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1283.438662, east_m: 1720.983945, course_deg: 331.921316, speed_mps: 10.945168}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
