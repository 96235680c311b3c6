schema: pelorus.scenario/1
name: "ho_000"
description: "generated HO (seed 1001, index 0): HO colregs CPA 138.1 m at 543 s"
duration_s: 790
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 283.55223, speed_mps: 5.32}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.32}
    - {north_m: 1453.512454, east_m: -6030.093646, speed_mps: 5.32}
vessels:
  - name: "HO 1"
    length_m: 30.1
    width_m: 8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3204.611737, east_m: -5137.504894, course_deg: 135.089323, speed_mps: 6.271012}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
