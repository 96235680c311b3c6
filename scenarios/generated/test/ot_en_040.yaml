schema: pelorus.scenario/1
name: "ot_en_040"
description: "generated OT_en (seed 2002, index 40): OT_en colregs CPA 182.5 m at 504 s"
duration_s: 750
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 16.863624, speed_mps: 4.67}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.67}
    - {north_m: 5265.881224, east_m: 1596.245967, speed_mps: 4.67}
vessels:
  - name: "OT_en 1"
    length_m: 31.7
    width_m: 9.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2189.279172, east_m: -0.924313, course_deg: 6.4738, speed_mps: 8.835043}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
