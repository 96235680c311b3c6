schema: pelorus.scenario/1
name: "ho_228"
description: "generated HO (seed 3003, index 228): HO colregs CPA 216.4 m at 463 s"
duration_s: 710
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 266.440581, speed_mps: 5.61}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.61}
    - {north_m: -371.452535, east_m: -5971.558308, speed_mps: 5.61}
vessels:
  - name: "HO 1"
    length_m: 7.3
    width_m: 1.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 563.185436, east_m: -3742.148969, course_deg: 113.565708, speed_mps: 2.748091}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
