schema: pelorus.scenario/1
name: "ms_191"
description: "generated MS (seed 2002, index 191): OT_en non_cooperating CPA 10.1 m at 356 s; OT_ing wrong_way CPA 226.8 m at 1123 s; OT_en colregs CPA 126.7 m at 331 s; OT_ing colregs CPA 219.3 m at 928 s"
duration_s: 1370
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 297.094919, speed_mps: 5.58}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.58}
    - {north_m: 4392.786953, east_m: -8586.136031, speed_mps: 5.58}
vessels:
  - name: "OT_en 1"
    length_m: 29.6
    width_m: 7.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -897.163294, east_m: 2440.384155, course_deg: 293.305573, speed_mps: 12.855029}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "OT_ing 2"
    length_m: 21.1
    width_m: 4.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1084.095902, east_m: -2663.584114, course_deg: 304.901275, speed_mps: 3.091499}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
  - name: "OT_en 3"
    length_m: 19.6
    width_m: 5.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2199.990704, east_m: 435.729334, course_deg: 323.802032, speed_mps: 11.268726}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_ing 4"
    length_m: 37.1
    width_m: 7.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1776.38382, east_m: -2322.633784, course_deg: 279.757141, speed_mps: 2.660587}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
