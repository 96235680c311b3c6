schema: pelorus.scenario/1
name: "ot_en_076"
description: "generated OT_en (seed 1001, index 76): OT_en colregs CPA 163.7 m at 573 s"
duration_s: 820
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 271.446146, speed_mps: 4.23}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.23}
    - {north_m: 138.012823, east_m: -5466.858186, speed_mps: 4.23}
vessels:
  - name: "OT_en 1"
    length_m: 12.2
    width_m: 3.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -605.742993, east_m: 2621.377654, course_deg: 279.36187, speed_mps: 8.841596}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
