schema: pelorus.scenario/1
name: "ho_182"
description: "generated HO (seed 3003, index 182): HO colregs CPA 254 m at 330 s"
duration_s: 570
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 123.737779, speed_mps: 6.38}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.38}
    - {north_m: -3130.527435, east_m: 4687.329467, speed_mps: 6.38}
vessels:
  - name: "HO 1"
    length_m: 6.6
    width_m: 1.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2750.662369, east_m: 2577.481912, course_deg: 324.3443, speed_mps: 5.219041}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
