schema: pelorus.scenario/1
name: "ho_036"
description: "generated HO (seed 2002, index 36): HO colregs CPA 47 m at 881 s"
duration_s: 1130
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 305.28974, speed_mps: 5.46}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.46}
    - {north_m: 4719.787104, east_m: -6668.526204, speed_mps: 5.46}
vessels:
  - name: "HO 1"
    length_m: 7
    width_m: 2.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4327.918518, east_m: -5386.020298, course_deg: 137.961968, speed_mps: 2.420108}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
