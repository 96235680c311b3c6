schema: pelorus.scenario/1
name: "ot_en_256"
description: "generated OT_en (seed 2002, index 256): OT_en non_cooperating CPA 261.6 m at 728 s"
duration_s: 970
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 95.999071, speed_mps: 4.59}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.59}
    - {north_m: -674.345005, east_m: 6416.964555, speed_mps: 4.59}
vessels:
  - name: "OT_en 1"
    length_m: 16.2
    width_m: 3.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3513.477736, east_m: -3155.461975, course_deg: 118.895661, speed_mps: 10.455532}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
