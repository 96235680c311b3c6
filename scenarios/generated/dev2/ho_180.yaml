schema: pelorus.scenario/1
name: "ho_180"
description: "generated HO (seed 3003, index 180): HO colregs CPA 71.9 m at 848 s"
duration_s: 1090
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 196.468415, speed_mps: 3.49}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.49}
    - {north_m: -5565.993509, east_m: -1645.385384, speed_mps: 3.49}
vessels:
  - name: "HO 1"
    length_m: 38.1
    width_m: 9.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4432.98985, east_m: -1540.879018, course_deg: 21.396692, speed_mps: 2.0467}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
