schema: pelorus.scenario/1
name: "ot_en_082"
description: "generated OT_en (seed 2002, index 82): OT_en colregs CPA 240.2 m at 1259 s"
duration_s: 1500
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 214.797325, speed_mps: 7.09}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.09}
    - {north_m: -10375.556952, east_m: -7210.481463, speed_mps: 7.09}
vessels:
  - name: "OT_en 1"
    length_m: 12.2
    width_m: 4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3653.964663, east_m: -612.398453, course_deg: 203.210523, speed_mps: 9.513815}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
