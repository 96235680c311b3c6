schema: pelorus.scenario/1
name: "ms_143"
description: "generated MS (seed 2002, index 143): OT_ing colregs CPA 161.6 m at 1180 s; OT_ing non_cooperating CPA 261.4 m at 767 s; HO colregs CPA 265.9 m at 806 s; OT_en colregs CPA 100.6 m at 1272 s"
duration_s: 1520
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 344.297555, speed_mps: 6.15}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.15}
    - {north_m: 10924.494896, east_m: -3071.240022, speed_mps: 6.15}
vessels:
  - name: "OT_ing 1"
    length_m: 38.1
    width_m: 8.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5189.958229, east_m: -2549.2158, course_deg: 14.21837, speed_mps: 1.5117}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_ing 2"
    length_m: 27.7
    width_m: 6.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3086.212118, east_m: -1749.432916, course_deg: 9.943511, speed_mps: 1.779893}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "HO 3"
    length_m: 26.4
    width_m: 9.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 7713.3785, east_m: -474.817435, course_deg: 191.678575, speed_mps: 3.691344}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_en 4"
    length_m: 9.2
    width_m: 3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4453.108022, east_m: -3512.621858, course_deg: 6.227329, speed_mps: 9.524146}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
