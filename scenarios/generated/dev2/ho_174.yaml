schema: pelorus.scenario/1
name: "ho_174"
description: "generated HO (seed 3003, index 174): HO colregs CPA 115.8 m at 401 s"
duration_s: 650
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 200.128028, speed_mps: 6.9}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.9}
    - {north_m: -6088.935281, east_m: -2231.612006, speed_mps: 6.9}
vessels:
  - name: "HO 1"
    length_m: 17.1
    width_m: 6.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4499.338181, east_m: -843.59944, course_deg: 353.414027, speed_mps: 4.830053}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
