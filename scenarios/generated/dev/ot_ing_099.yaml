schema: pelorus.scenario/1
name: "ot_ing_099"
description: "generated OT_ing (seed 1001, index 99): OT_ing colregs CPA 71.4 m at 1402 s"
duration_s: 1650
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 333.778718, speed_mps: 6.99}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.99}
    - {north_m: 12140.825861, east_m: -5979.629559, speed_mps: 6.99}
vessels:
  - name: "OT_ing 1"
    length_m: 14.7
    width_m: 4.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4593.56115, east_m: -3537.075407, course_deg: 350.136247, speed_mps: 3.072033}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
