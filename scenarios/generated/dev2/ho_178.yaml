schema: pelorus.scenario/1
name: "ho_178"
description: "generated HO (seed 3003, index 178): HO colregs CPA 132.8 m at 454 s"
duration_s: 700
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 333.745983, speed_mps: 7.19}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.19}
    - {north_m: 6307.487881, east_m: -3111.058604, speed_mps: 7.19}
vessels:
  - name: "HO 1"
    length_m: 22.8
    width_m: 6.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4208.06652, east_m: -3507.239515, course_deg: 124.844509, speed_mps: 5.262631}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
