schema: pelorus.scenario/1
name: "ot_en_028"
description: "generated OT_en (seed 2002, index 28): OT_en colregs CPA 115.6 m at 685 s"
duration_s: 930
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 115.838842, speed_mps: 5.43}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.43}
    - {north_m: -3072.637868, east_m: 6345.075771, speed_mps: 5.43}
vessels:
  - name: "OT_en 1"
    length_m: 11.4
    width_m: 3.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2518.048252, east_m: -3764.864295, course_deg: 121.00131, speed_mps: 12.003371}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
