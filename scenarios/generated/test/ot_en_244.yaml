schema: pelorus.scenario/1
name: "ot_en_244"
description: "generated OT_en (seed 2002, index 244): OT_en colregs CPA 8.2 m at 966 s"
duration_s: 1210
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 42.669317, speed_mps: 6.39}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.39}
    - {north_m: 7155.648624, east_m: 6595.951059, speed_mps: 6.39}
vessels:
  - name: "OT_en 1"
    length_m: 11.8
    width_m: 3.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3979.214231, east_m: -595.623495, course_deg: 29.250739, speed_mps: 10.10812}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
