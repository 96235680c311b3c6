schema: pelorus.scenario/1
name: "ms_077"
description: "generated MS (seed 1001, index 77): HO colregs CPA 2.6 m at 481 s; OT_en colregs CPA 47.1 m at 359 s; HO wrong_way CPA 260.7 m at 436 s; HO colregs CPA 2.9 m at 708 s"
duration_s: 950
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 276.039428, speed_mps: 7.17}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.17}
    - {north_m: 927.082678, east_m: -8762.593792, speed_mps: 7.17}
vessels:
  - name: "HO 1"
    length_m: 23.6
    width_m: 4.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 80.304078, east_m: -4571.85708, course_deg: 75.939852, speed_mps: 2.440915}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_en 2"
    length_m: 33.8
    width_m: 7.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1902.635735, east_m: 1334.485755, course_deg: 299.713496, speed_mps: 12.36599}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "HO 3"
    length_m: 20.1
    width_m: 4.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 187.376843, east_m: -5810.897193, course_deg: 92.524824, speed_mps: 6.145149}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
  - name: "HO 4"
    length_m: 32.5
    width_m: 6.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -492.308745, east_m: -7921.044867, course_deg: 70.399571, speed_mps: 4.309665}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
