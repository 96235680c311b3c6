schema: pelorus.scenario/1
name: "ot_ing_099"
description: "generated OT_ing (seed 2002, index 99): OT_ing colregs CPA 197.4 m at 1495 s"
duration_s: 1740
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 315.696615, speed_mps: 3.37}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.37}
    - {north_m: 5627.739989, east_m: -5492.53066, speed_mps: 3.37}
vessels:
  - name: "OT_ing 1"
    length_m: 11.8
    width_m: 3.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 141.386756, east_m: -2159.118085, course_deg: 339.563976, speed_mps: 2.613661}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
