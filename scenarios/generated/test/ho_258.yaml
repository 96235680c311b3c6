schema: pelorus.scenario/1
name: "ho_258"
description: "generated HO (seed 2002, index 258): HO colregs CPA 248.4 m at 344 s"
duration_s: 590
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 307.765424, speed_mps: 7.72}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.72}
    - {north_m: 4014.356937, east_m: -5181.731508, speed_mps: 7.72}
vessels:
  - name: "HO 1"
    length_m: 33.1
    width_m: 11.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3316.048969, east_m: -3493.385335, course_deg: 133.9758, speed_mps: 6.285314}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
