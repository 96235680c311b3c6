schema: pelorus.scenario/1
name: "ot_en_064"
description: "generated OT_en (seed 2002, index 64): OT_en colregs CPA 137.4 m at 843 s"
duration_s: 1090
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 230.695384, speed_mps: 7.03}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.03}
    - {north_m: -6120.771774, east_m: -7476.892682, speed_mps: 7.03}
vessels:
  - name: "OT_en 1"
    length_m: 13.8
    width_m: 3.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4649.754622, east_m: 3394.15973, course_deg: 222.843184, speed_mps: 13.726637}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
