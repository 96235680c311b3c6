schema: pelorus.scenario/1
name: "ot_en_190"
description: "generated OT_en (seed 2002, index 190): OT_en colregs CPA 81.7 m at 989 s"
duration_s: 1230
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 338.98588, speed_mps: 3.35}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.35}
    - {north_m: 5713.438285, east_m: -2194.799128, speed_mps: 3.35}
vessels:
  - name: "OT_en 1"
    length_m: 14
    width_m: 4.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2895.942956, east_m: -15.758777, course_deg: 348.170664, speed_mps: 6.185434}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
