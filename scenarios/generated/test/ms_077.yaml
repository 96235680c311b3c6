schema: pelorus.scenario/1
name: "ms_077"
description: "generated MS (seed 2002, index 77): HO colregs CPA 58.8 m at 634 s; OT_ing non_cooperating CPA 211.3 m at 993 s; HO colregs CPA 185.6 m at 315 s"
duration_s: 1240
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 17.719366, speed_mps: 4.34}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.34}
    - {north_m: 7031.407026, east_m: 2246.627204, speed_mps: 4.34}
vessels:
  - name: "HO 1"
    length_m: 6.5
    width_m: 1.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5350.777149, east_m: 784.257438, course_deg: 177.665376, speed_mps: 4.320035}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_ing 2"
    length_m: 13.6
    width_m: 2.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2921.555948, east_m: -498.464494, course_deg: 58.542715, speed_mps: 2.379427}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "HO 3"
    length_m: 29.2
    width_m: 6.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2649.729057, east_m: 753.307712, course_deg: 201.7237, speed_mps: 4.39514}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
