schema: pelorus.scenario/1
name: "ot_en_028"
description: "generated OT_en (seed 1001, index 28): OT_en colregs CPA 251.7 m at 475 s"
duration_s: 720
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 90.473794, speed_mps: 5.18}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.18}
    - {north_m: -47.379088, east_m: 5729.404104, speed_mps: 5.18}
vessels:
  - name: "OT_en 1"
    length_m: 15.2
    width_m: 4.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 352.343412, east_m: -2496.715699, course_deg: 97.182644, speed_mps: 10.391112}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
