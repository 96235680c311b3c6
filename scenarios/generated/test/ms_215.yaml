schema: pelorus.scenario/1
name: "ms_215"
description: "generated MS (seed 2002, index 215): CR_SO colregs CPA 246.4 m at 534 s; HO colregs CPA 75.3 m at 307 s"
duration_s: 780
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 251.166047, speed_mps: 7.8}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.8}
    - {north_m: -2609.730398, east_m: -7651.167444, speed_mps: 7.8}
vessels:
  - name: "CR_SO 1"
    length_m: 13.9
    width_m: 3.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3627.641916, east_m: 744.68038, course_deg: 297.51458, speed_mps: 9.380079}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "HO 2"
    length_m: 20.7
    width_m: 6.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1517.806677, east_m: -3067.686157, course_deg: 43.337318, speed_mps: 3.63149}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
