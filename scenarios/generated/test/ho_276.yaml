schema: pelorus.scenario/1
name: "ho_276"
description: "generated HO (seed 2002, index 276): HO colregs CPA 54.3 m at 369 s"
duration_s: 610
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 95.925495, speed_mps: 6.15}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.15}
    - {north_m: -593.756928, east_m: 5720.769613, speed_mps: 6.15}
vessels:
  - name: "HO 1"
    length_m: 13.8
    width_m: 4.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -619.126184, east_m: 4591.979665, course_deg: 278.04481, speed_mps: 6.405236}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
