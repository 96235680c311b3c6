schema: pelorus.scenario/1
name: "ho_222"
description: "generated HO (seed 2002, index 222): HO colregs CPA 151.5 m at 309 s"
duration_s: 550
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 249.300149, speed_mps: 5.65}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.65}
    - {north_m: -1805.360342, east_m: -4777.785081, speed_mps: 5.65}
vessels:
  - name: "HO 1"
    length_m: 9.8
    width_m: 2.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1315.818502, east_m: -2803.695004, course_deg: 52.866511, speed_mps: 4.462757}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
