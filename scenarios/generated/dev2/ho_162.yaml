schema: pelorus.scenario/1
name: "ho_162"
description: "generated HO (seed 3003, index 162): HO colregs CPA 174.2 m at 440 s"
duration_s: 690
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 98.271999, speed_mps: 5.81}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.81}
    - {north_m: -864.516049, east_m: 5946.384718, speed_mps: 5.81}
vessels:
  - name: "HO 1"
    length_m: 29.9
    width_m: 10.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -625.701853, east_m: 4020.077494, course_deg: 286.419252, speed_mps: 3.43992}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
