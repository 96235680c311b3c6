schema: pelorus.scenario/1
name: "ot_ing_087"
description: "generated OT_ing (seed 2002, index 87): OT_ing colregs CPA 57.1 m at 606 s"
duration_s: 850
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 198.544406, speed_mps: 6.78}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.78}
    - {north_m: -7359.925242, east_m: -2468.940953, speed_mps: 6.78}
vessels:
  - name: "OT_ing 1"
    length_m: 29.4
    width_m: 9.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2531.267502, east_m: -1079.378542, course_deg: 191.787478, speed_mps: 2.26222}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
