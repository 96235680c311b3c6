schema: pelorus.scenario/1
name: "ms_227"
description: "generated MS (seed 2002, index 227): OT_en colregs CPA 46.9 m at 1084 s; HO colregs CPA 64.1 m at 387 s"
duration_s: 1330
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 11.68992, speed_mps: 3.95}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.95}
    - {north_m: 7103.051327, east_m: 1469.668024, speed_mps: 3.95}
vessels:
  - name: "OT_en 1"
    length_m: 12
    width_m: 3.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2833.645436, east_m: -3799.846905, course_deg: 33.294343, speed_mps: 7.796559}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "HO 2"
    length_m: 28.2
    width_m: 6.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3295.410156, east_m: 271.334682, course_deg: 180.819596, speed_mps: 4.639816}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
