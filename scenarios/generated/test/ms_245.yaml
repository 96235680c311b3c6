schema: pelorus.scenario/1
name: "ms_245"
description: "generated MS (seed 2002, index 245): HO colregs CPA 91.9 m at 476 s; CR_SO non_cooperating CPA 58.5 m at 882 s"
duration_s: 1130
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 209.897812, speed_mps: 3.42}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.42}
    - {north_m: -5084.114286, east_m: -2923.237091, speed_mps: 3.42}
vessels:
  - name: "HO 1"
    length_m: 38.7
    width_m: 9.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2700.711936, east_m: -2260.936127, course_deg: 51.004997, speed_mps: 4.110387}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_SO 2"
    length_m: 14.9
    width_m: 3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4223.446961, east_m: 2928.780337, course_deg: 290.511957, speed_mps: 5.305532}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
