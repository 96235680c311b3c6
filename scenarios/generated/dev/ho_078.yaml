schema: pelorus.scenario/1
name: "ho_078"
description: "generated HO (seed 1001, index 78): HO colregs CPA 64.6 m at 457 s"
duration_s: 700
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 90.460761, speed_mps: 6.69}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.69}
    - {north_m: -53.742727, east_m: 6682.783905, speed_mps: 6.69}
vessels:
  - name: "HO 1"
    length_m: 33.7
    width_m: 7.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -78.703597, east_m: 4189.799219, course_deg: 269.470349, speed_mps: 2.472598}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
