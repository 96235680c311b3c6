schema: pelorus.scenario/1
name: "ot_ing_087"
description: "generated OT_ing (seed 1001, index 87): OT_ing colregs CPA 4.2 m at 1347 s"
duration_s: 1590
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 244.722285, speed_mps: 4.09}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.09}
    - {north_m: -3630.876347, east_m: -7688.917125, speed_mps: 4.09}
vessels:
  - name: "OT_ing 1"
    length_m: 37.4
    width_m: 10.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 163.37701, east_m: -2642.490141, course_deg: 222.870537, speed_mps: 2.552742}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
