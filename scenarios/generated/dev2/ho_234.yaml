schema: pelorus.scenario/1
name: "ho_234"
description: "generated HO (seed 3003, index 234): HO colregs CPA 29.6 m at 378 s"
duration_s: 620
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 98.21797, speed_mps: 3.5}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.5}
    - {north_m: -596.057081, east_m: 4127.180146, speed_mps: 3.5}
vessels:
  - name: "HO 1"
    length_m: 23.4
    width_m: 5.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 318.490103, east_m: 2891.207806, course_deg: 251.225298, speed_mps: 4.41626}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
