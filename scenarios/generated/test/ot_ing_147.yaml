schema: pelorus.scenario/1
name: "ot_ing_147"
description: "generated OT_ing (seed 2002, index 147): OT_ing colregs CPA 269.2 m at 543 s"
duration_s: 790
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 52.145707, speed_mps: 7.82}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.82}
    - {north_m: 5018.352102, east_m: 6456.977235, speed_mps: 7.82}
vessels:
  - name: "OT_ing 1"
    length_m: 27
    width_m: 9.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1513.133932, east_m: 1770.020934, course_deg: 47.433202, speed_mps: 3.584412}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
