schema: pelorus.scenario/1
name: "ot_ing_063"
description: "generated OT_ing (seed 2002, index 63): OT_ing colregs CPA 193.8 m at 1118 s"
duration_s: 1360
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 165.800019, speed_mps: 3.32}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.32}
    - {north_m: -6316.130868, east_m: 1598.224607, speed_mps: 3.32}
vessels:
  - name: "OT_ing 1"
    length_m: 18.1
    width_m: 4.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2425.432843, east_m: 313.292202, course_deg: 161.423817, speed_mps: 1.144007}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
