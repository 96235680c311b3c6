schema: pelorus.scenario/1
name: "ot_ing_093"
description: "generated OT_ing (seed 1001, index 93): OT_ing colregs CPA 196.5 m at 1280 s"
duration_s: 1520
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 67.557047, speed_mps: 4.4}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.4}
    - {north_m: 3316.760266, east_m: 8029.97169, speed_mps: 4.4}
vessels:
  - name: "OT_ing 1"
    length_m: 13.6
    width_m: 3.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2515.987454, east_m: 3867.814051, course_deg: 109.966182, speed_mps: 1.20551}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
