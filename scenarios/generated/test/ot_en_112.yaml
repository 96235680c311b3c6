schema: pelorus.scenario/1
name: "ot_en_112"
description: "generated OT_en (seed 2002, index 112): OT_en colregs CPA 110.9 m at 721 s"
duration_s: 970
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 167.585022, speed_mps: 6.1}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.1}
    - {north_m: -7731.869733, east_m: 1702.080913, speed_mps: 6.1}
vessels:
  - name: "OT_en 1"
    length_m: 37.6
    width_m: 9.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4561.134754, east_m: 3459.750715, course_deg: 195.209285, speed_mps: 12.826055}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
