schema: pelorus.scenario/1
name: "ot_en_076"
description: "generated OT_en (seed 2002, index 76): OT_en wrong_way CPA 232 m at 592 s"
duration_s: 840
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 277.926205, speed_mps: 4.9}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.9}
    - {north_m: 843.381417, east_m: -6057.570783, speed_mps: 4.9}
vessels:
  - name: "OT_en 1"
    length_m: 37.3
    width_m: 12.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -449.816586, east_m: 4243.918787, course_deg: 278.664202, speed_mps: 12.10062}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
