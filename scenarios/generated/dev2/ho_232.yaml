schema: pelorus.scenario/1
name: "ho_232"
description: "generated HO (seed 3003, index 232): HO colregs CPA 35.5 m at 769 s"
duration_s: 1010
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 206.370766, speed_mps: 4.49}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.49}
    - {north_m: -5854.868581, east_m: -2902.659454, speed_mps: 4.49}
vessels:
  - name: "HO 1"
    length_m: 13.1
    width_m: 2.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4050.310586, east_m: -2315.360153, course_deg: 37.612165, speed_mps: 1.600813}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
