schema: pelorus.scenario/1
name: "ot_ing_009"
description: "generated OT_ing (seed 2002, index 9): OT_ing colregs CPA 259.8 m at 1409 s"
duration_s: 1650
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 177.727535, speed_mps: 4.71}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.71}
    - {north_m: -9763.81536, east_m: 387.455633, speed_mps: 4.71}
vessels:
  - name: "OT_ing 1"
    length_m: 30.1
    width_m: 7.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3337.535991, east_m: -2078.447352, course_deg: 143.469615, speed_mps: 3.043204}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
