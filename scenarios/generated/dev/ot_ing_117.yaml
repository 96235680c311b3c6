schema: pelorus.scenario/1
name: "ot_ing_117"
description: "generated OT_ing (seed 1001, index 117): OT_ing colregs CPA 133.9 m at 765 s"
duration_s: 1010
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 214.823865, speed_mps: 7.77}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.77}
    - {north_m: -8084.089369, east_m: -5623.583765, speed_mps: 7.77}
vessels:
  - name: "OT_ing 1"
    length_m: 22.4
    width_m: 5.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4594.149871, east_m: -1605.00751, course_deg: 258.705879, speed_mps: 2.218115}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
