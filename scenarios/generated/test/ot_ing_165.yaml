schema: pelorus.scenario/1
name: "ot_ing_165"
description: "generated OT_ing (seed 2002, index 165): OT_ing colregs CPA 159.6 m at 1410 s"
duration_s: 1650
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 289.261217, speed_mps: 6.11}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.11}
    - {north_m: 3985.390544, east_m: -11405.231452, speed_mps: 6.11}
vessels:
  - name: "OT_ing 1"
    length_m: 7.4
    width_m: 2.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3407.215778, east_m: -4943.207268, course_deg: 262.077589, speed_mps: 2.221409}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
