schema: pelorus.scenario/1
name: "ho_014"
description: "generated HO (seed 3003, index 14): HO colregs CPA 121.7 m at 357 s"
duration_s: 600
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 29.966775, speed_mps: 6.55}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.55}
    - {north_m: 5137.249148, east_m: 2962.02147, speed_mps: 6.55}
vessels:
  - name: "HO 1"
    length_m: 35.3
    width_m: 9.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3837.551339, east_m: 2943.096426, course_deg: 227.154909, speed_mps: 7.129675}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
