schema: pelorus.scenario/1
name: "ho_018"
description: "generated HO (seed 2002, index 18): HO colregs CPA 218.9 m at 340 s"
duration_s: 590
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 69.437102, speed_mps: 7.22}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.22}
    - {north_m: 2198.663567, east_m: 5860.970445, speed_mps: 7.22}
vessels:
  - name: "HO 1"
    length_m: 35.4
    width_m: 11.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1331.174941, east_m: 4548.134972, course_deg: 252.763335, speed_mps: 6.699817}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
