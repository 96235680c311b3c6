schema: pelorus.scenario/1
name: "ho_188"
description: "generated HO (seed 3003, index 188): HO colregs CPA 247.9 m at 489 s"
duration_s: 730
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 358.580569, speed_mps: 4.42}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.42}
    - {north_m: 5224.996201, east_m: -129.469165, speed_mps: 4.42}
vessels:
  - name: "HO 1"
    length_m: 23.7
    width_m: 6.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5039.031415, east_m: 871.026239, course_deg: 202.456889, speed_mps: 6.239006}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
