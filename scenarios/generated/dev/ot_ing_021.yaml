schema: pelorus.scenario/1
name: "ot_ing_021"
description: "generated OT_ing (seed 1001, index 21): OT_ing colregs CPA 7 m at 1347 s"
duration_s: 1590
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 166.261425, speed_mps: 3.3}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.3}
    - {north_m: -7039.659329, east_m: 1721.105905, speed_mps: 3.3}
vessels:
  - name: "OT_ing 1"
    length_m: 29.5
    width_m: 8.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2369.516132, east_m: 1087.729001, course_deg: 181.116024, speed_mps: 1.449585}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
