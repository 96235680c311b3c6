schema: pelorus.scenario/1
name: "ho_144"
description: "generated HO (seed 2002, index 144): HO colregs CPA 169.1 m at 399 s"
duration_s: 640
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 162.192125, speed_mps: 4.15}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.15}
    - {north_m: -4432.918787, east_m: 1423.926623, speed_mps: 4.15}
vessels:
  - name: "HO 1"
    length_m: 29
    width_m: 6.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3099.900815, east_m: 943.705824, course_deg: 337.860449, speed_mps: 3.962207}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
