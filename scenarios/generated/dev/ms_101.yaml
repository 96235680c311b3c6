schema: pelorus.scenario/1
name: "ms_101"
description: "generated MS (seed 1001, index 101): CR_GW colregs CPA 237 m at 638 s; OT_ing colregs CPA 219.7 m at 810 s; HO colregs CPA 106.9 m at 584 s"
duration_s: 1060
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 246.849209, speed_mps: 7.58}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.58}
    - {north_m: -3945.205307, east_m: -9226.731064, speed_mps: 7.58}
vessels:
  - name: "CR_GW 1"
    length_m: 19.9
    width_m: 4.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1148.595923, east_m: -7665.902309, course_deg: 106.941133, speed_mps: 5.316327}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_ing 2"
    length_m: 32.8
    width_m: 7.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -776.346971, east_m: -3466.238605, course_deg: 237.518987, speed_mps: 3.280278}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "HO 3"
    length_m: 25.3
    width_m: 5.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2395.843233, east_m: -5332.944069, course_deg: 58.306321, speed_mps: 2.45795}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
