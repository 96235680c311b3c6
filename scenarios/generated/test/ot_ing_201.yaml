schema: pelorus.scenario/1
name: "ot_ing_201"
description: "generated OT_ing (seed 2002, index 201): OT_ing colregs CPA 66.2 m at 1406 s"
duration_s: 1650
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 255.155409, speed_mps: 4.13}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.13}
    - {north_m: -2258.258342, east_m: -8520.309825, speed_mps: 4.13}
vessels:
  - name: "OT_ing 1"
    length_m: 19.7
    width_m: 6.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 742.662983, east_m: -2749.752332, course_deg: 231.470843, speed_mps: 2.619388}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
