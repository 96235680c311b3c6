schema: pelorus.scenario/1
name: "ho_268"
description: "generated HO (seed 3003, index 268): HO non_cooperating CPA 133.6 m at 471 s"
duration_s: 720
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 45.911156, speed_mps: 4.85}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.85}
    - {north_m: 3821.185092, east_m: 3944.693714, speed_mps: 4.85}
vessels:
  - name: "HO 1"
    length_m: 29.1
    width_m: 8.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3780.446655, east_m: 2803.638759, course_deg: 211.026163, speed_mps: 5.227621}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
