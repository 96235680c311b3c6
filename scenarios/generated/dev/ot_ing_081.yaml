schema: pelorus.scenario/1
name: "ot_ing_081"
description: "generated OT_ing (seed 1001, index 81): OT_ing colregs CPA 193.7 m at 1337 s"
duration_s: 1580
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 102.641353, speed_mps: 5.75}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.75}
    - {north_m: -2425.925039, east_m: 10816.28923, speed_mps: 5.75}
vessels:
  - name: "OT_ing 1"
    length_m: 13
    width_m: 3.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 223.952441, east_m: 5415.699652, course_deg: 129.41434, speed_mps: 2.017573}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
