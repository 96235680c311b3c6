schema: pelorus.scenario/1
name: "ho_044"
description: "generated HO (seed 3003, index 44): HO colregs CPA 19.8 m at 344 s"
duration_s: 590
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 226.140349, speed_mps: 3.71}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.71}
    - {north_m: -2902.464651, east_m: -3020.361263, speed_mps: 3.71}
vessels:
  - name: "HO 1"
    length_m: 25.7
    width_m: 6.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2477.275526, east_m: -1750.119615, course_deg: 26.887356, speed_mps: 5.225707}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
