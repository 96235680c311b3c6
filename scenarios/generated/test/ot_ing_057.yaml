schema: pelorus.scenario/1
name: "ot_ing_057"
description: "generated OT_ing (seed 2002, index 57): OT_ing colregs CPA 171.7 m at 752 s"
duration_s: 1000
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 76.820457, speed_mps: 4.64}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.64}
    - {north_m: 1513.941515, east_m: 6465.104878, speed_mps: 4.64}
vessels:
  - name: "OT_ing 1"
    length_m: 14.5
    width_m: 4.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1053.59681, east_m: 2123.281952, course_deg: 106.574137, speed_mps: 1.889948}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
