schema: pelorus.scenario/1
name: "ho_230"
description: "generated HO (seed 3003, index 230): HO colregs CPA 68.4 m at 445 s"
duration_s: 690
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 242.056578, speed_mps: 3.32}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.32}
    - {north_m: -2010.666516, east_m: -3790.538854, speed_mps: 3.32}
vessels:
  - name: "HO 1"
    length_m: 27.2
    width_m: 7.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1292.92068, east_m: -1953.108546, course_deg: 51.570376, speed_mps: 1.958161}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
