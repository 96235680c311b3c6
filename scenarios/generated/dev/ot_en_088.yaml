schema: pelorus.scenario/1
name: "ot_en_088"
description: "generated OT_en (seed 1001, index 88): OT_en colregs CPA 33.2 m at 324 s"
duration_s: 570
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 349.411961, speed_mps: 6.1}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.1}
    - {north_m: 5383.747111, east_m: -1006.377684, speed_mps: 6.1}
vessels:
  - name: "OT_en 1"
    length_m: 37.6
    width_m: 13.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2200.039334, east_m: 675.985087, course_deg: 346.364137, speed_mps: 13.18474}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
