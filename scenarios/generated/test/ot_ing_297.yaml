schema: pelorus.scenario/1
name: "ot_ing_297"
description: "generated OT_ing (seed 2002, index 297): OT_ing colregs CPA 55.2 m at 589 s"
duration_s: 830
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 49.736158, speed_mps: 6.89}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.89}
    - {north_m: 4988.660276, east_m: 5889.957414, speed_mps: 6.89}
vessels:
  - name: "OT_ing 1"
    length_m: 10.6
    width_m: 3.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1760.89419, east_m: 2577.025402, course_deg: 34.057296, speed_mps: 1.675829}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
