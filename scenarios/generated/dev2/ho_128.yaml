schema: pelorus.scenario/1
name: "ho_128"
description: "generated HO (seed 3003, index 128): HO colregs CPA 161.3 m at 364 s"
duration_s: 610
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 19.52835, speed_mps: 5.82}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.82}
    - {north_m: 5230.931435, east_m: 1855.283364, speed_mps: 5.82}
vessels:
  - name: "HO 1"
    length_m: 34.4
    width_m: 9.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3694.448012, east_m: 800.6216, course_deg: 177.8127, speed_mps: 4.750596}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
