schema: pelorus.scenario/1
name: "ot_ing_159"
description: "generated OT_ing (seed 2002, index 159): OT_ing colregs CPA 133.9 m at 1351 s"
duration_s: 1600
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 325.706031, speed_mps: 4.35}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.35}
    - {north_m: 7402.372147, east_m: -5048.414265, speed_mps: 4.35}
vessels:
  - name: "OT_ing 1"
    length_m: 25
    width_m: 6.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2568.859329, east_m: -2236.618315, course_deg: 337.656985, speed_mps: 1.903519}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
