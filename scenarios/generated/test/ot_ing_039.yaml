schema: pelorus.scenario/1
name: "ot_ing_039"
description: "generated OT_ing (seed 2002, index 39): OT_ing colregs CPA 76.6 m at 1229 s"
duration_s: 1470
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 242.873204, speed_mps: 6.84}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.84}
    - {north_m: -5496.520908, east_m: -10728.767914, speed_mps: 6.84}
vessels:
  - name: "OT_ing 1"
    length_m: 39.5
    width_m: 9.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1428.853513, east_m: -6191.810547, course_deg: 209.30899, speed_mps: 2.173808}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
