schema: pelorus.scenario/1
name: "ho_246"
description: "generated HO (seed 2002, index 246): HO colregs CPA 172 m at 436 s"
duration_s: 680
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 181.503029, speed_mps: 3.85}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.85}
    - {north_m: -4616.41113, east_m: -121.129167, speed_mps: 3.85}
vessels:
  - name: "HO 1"
    length_m: 35.2
    width_m: 7.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2482.354538, east_m: 367.31156, course_deg: 343.658591, speed_mps: 1.955508}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
