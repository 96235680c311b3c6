schema: pelorus.scenario/1
name: "ot_ing_291"
description: "generated OT_ing (seed 2002, index 291): OT_ing colregs CPA 185.7 m at 989 s"
duration_s: 1230
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 148.015064, speed_mps: 7.05}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.05}
    - {north_m: -9051.431718, east_m: 5652.6539, speed_mps: 7.05}
vessels:
  - name: "OT_ing 1"
    length_m: 34.9
    width_m: 7.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4355.323924, east_m: 2930.350364, course_deg: 147.77594, speed_mps: 1.747161}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
