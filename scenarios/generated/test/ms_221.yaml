schema: pelorus.scenario/1
name: "ms_221"
description: "generated MS (seed 2002, index 221): HO colregs CPA 25.6 m at 685 s; OT_ing non_cooperating CPA 107.4 m at 878 s; CR_GW non_cooperating CPA 13.2 m at 802 s"
duration_s: 1120
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 15.860782, speed_mps: 4}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4}
    - {north_m: 6233.297345, east_m: 1770.989612, speed_mps: 4}
vessels:
  - name: "HO 1"
    length_m: 24.8
    width_m: 5.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 6454.102005, east_m: 2314.235557, course_deg: 201.934559, speed_mps: 6.026153}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_ing 2"
    length_m: 13.3
    width_m: 2.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2295.882278, east_m: 455.73616, course_deg: 29.77385, speed_mps: 1.399873}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "CR_GW 3"
    length_m: 12.7
    width_m: 3.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1858.985169, east_m: 6408.796803, course_deg: 282.369432, speed_mps: 7.061431}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
