schema: pelorus.scenario/1
name: "ot_en_034"
description: "generated OT_en (seed 1001, index 34): OT_en non_cooperating CPA 79.4 m at 679 s"
duration_s: 920
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 326.797811, speed_mps: 7.25}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.25}
    - {north_m: 7254.565239, east_m: -4747.650281, speed_mps: 7.25}
vessels:
  - name: "OT_en 1"
    length_m: 22.2
    width_m: 6.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5218.699777, east_m: -2447.92055, course_deg: 358.03706, speed_mps: 13.805484}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
