schema: pelorus.scenario/1
name: "ho_042"
description: "generated HO (seed 3003, index 42): HO colregs CPA 172.3 m at 455 s"
duration_s: 700
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 60.302987, speed_mps: 6.99}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.99}
    - {north_m: 3414.884444, east_m: 5987.65507, speed_mps: 6.99}
vessels:
  - name: "HO 1"
    length_m: 6.8
    width_m: 2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5332.000822, east_m: 5000.094076, course_deg: 212.990305, speed_mps: 9.525529}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
