schema: pelorus.scenario/1
name: "ms_197"
description: "generated MS (seed 2002, index 197): OT_en colregs CPA 67.8 m at 888 s; OT_en colregs CPA 71.8 m at 867 s; OT_en colregs CPA 125.7 m at 655 s"
duration_s: 1130
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 87.648077, speed_mps: 4.15}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.15}
    - {north_m: 274.518813, east_m: 6683.864875, speed_mps: 4.15}
vessels:
  - name: "OT_en 1"
    length_m: 33.7
    width_m: 9.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -804.320953, east_m: -4155.186348, course_deg: 83.538707, speed_mps: 8.897872}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_en 2"
    length_m: 16.4
    width_m: 3.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 598.399999, east_m: -3079.586658, course_deg: 93.251152, speed_mps: 7.723183}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_en 3"
    length_m: 29.5
    width_m: 9.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1105.681654, east_m: -3209.17221, course_deg: 98.340748, speed_mps: 9.201162}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
