schema: pelorus.scenario/1
name: "ms_047"
description: "generated MS (seed 2002, index 47): OT_ing non_cooperating CPA 255.1 m at 1223 s; OT_ing colregs CPA 218.4 m at 972 s"
duration_s: 1470
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 314.113852, speed_mps: 3.28}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.28}
    - {north_m: 4748.422954, east_m: -4897.622486, speed_mps: 3.28}
vessels:
  - name: "OT_ing 1"
    length_m: 32.5
    width_m: 10.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2439.169914, east_m: -1473.425205, course_deg: 278.418303, speed_mps: 1.352506}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "OT_ing 2"
    length_m: 6.6
    width_m: 1.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 991.753739, east_m: -1788.879098, course_deg: 343.795426, speed_mps: 1.530722}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
