schema: pelorus.scenario/1
name: "ot_ing_105"
description: "generated OT_ing (seed 2002, index 105): OT_ing colregs CPA 23.8 m at 760 s"
duration_s: 1010
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 334.67489, speed_mps: 7.65}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.65}
    - {north_m: 8791.736362, east_m: -4160.549723, speed_mps: 7.65}
vessels:
  - name: "OT_ing 1"
    length_m: 34.3
    width_m: 7.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2894.023836, east_m: -2681.833573, course_deg: 5.09538, speed_mps: 3.140932}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
