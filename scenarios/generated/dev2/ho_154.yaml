schema: pelorus.scenario/1
name: "ho_154"
description: "generated HO (seed 3003, index 154): HO colregs CPA 243.8 m at 534 s"
duration_s: 780
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 31.33249, speed_mps: 3.61}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.61}
    - {north_m: 4113.483466, east_m: 2504.233098, speed_mps: 3.61}
vessels:
  - name: "HO 1"
    length_m: 37
    width_m: 10.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2523.408752, east_m: 2745.838421, course_deg: 236.286863, speed_mps: 3.530702}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
