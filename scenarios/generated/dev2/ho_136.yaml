schema: pelorus.scenario/1
name: "ho_136"
description: "generated HO (seed 3003, index 136): HO colregs CPA 91.1 m at 474 s"
duration_s: 720
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 98.550521, speed_mps: 3.55}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.55}
    - {north_m: -677.39259, east_m: 4505.360727, speed_mps: 3.55}
vessels:
  - name: "HO 1"
    length_m: 9.8
    width_m: 3.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -594.421091, east_m: 4242.006265, course_deg: 275.598675, speed_mps: 5.49101}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
