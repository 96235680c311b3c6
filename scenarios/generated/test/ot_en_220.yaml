schema: pelorus.scenario/1
name: "ot_en_220"
description: "generated OT_en (seed 2002, index 220): OT_en colregs CPA 233.6 m at 1129 s"
duration_s: 1370
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 214.261029, speed_mps: 3.51}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.51}
    - {north_m: -5627.263885, east_m: -3833.053203, speed_mps: 3.51}
vessels:
  - name: "OT_en 1"
    length_m: 21.1
    width_m: 4.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5862.547999, east_m: -864.834886, course_deg: 187.119367, speed_mps: 8.119589}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
