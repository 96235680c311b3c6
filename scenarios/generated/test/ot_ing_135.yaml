schema: pelorus.scenario/1
name: "ot_ing_135"
description: "generated OT_ing (seed 2002, index 135): OT_ing colregs CPA 152.6 m at 763 s"
duration_s: 1010
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 312.273893, speed_mps: 4.77}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.77}
    - {north_m: 4586.099286, east_m: -5044.673095, speed_mps: 4.77}
vessels:
  - name: "OT_ing 1"
    length_m: 12.2
    width_m: 3.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2063.443273, east_m: -1291.105953, course_deg: 290.356837, speed_mps: 1.787037}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
