schema: pelorus.scenario/1
name: "ms_011"
description: "generated MS (seed 2002, index 11): HO colregs CPA 143.4 m at 570 s; HO non_cooperating CPA 250.7 m at 388 s; CR_GW non_cooperating CPA 242.6 m at 608 s"
duration_s: 850
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 271.442264, speed_mps: 4.08}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.08}
    - {north_m: 137.627397, east_m: -5466.267712, speed_mps: 4.08}
vessels:
  - name: "HO 1"
    length_m: 28.1
    width_m: 9.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -296.755406, east_m: -5695.047699, course_deg: 81.562869, speed_mps: 5.958749}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "HO 2"
    length_m: 9.7
    width_m: 2.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -222.526755, east_m: -3167.9068, course_deg: 89.574764, speed_mps: 4.074861}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "CR_GW 3"
    length_m: 17.3
    width_m: 4.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2160.437085, east_m: -5095.876819, course_deg: 124.709731, speed_mps: 5.402886}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
