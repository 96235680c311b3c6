schema: pelorus.scenario/1
name: "ot_en_208"
description: "generated OT_en (seed 2002, index 208): OT_en colregs CPA 147.4 m at 475 s"
duration_s: 720
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 195.258095, speed_mps: 3.64}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.64}
    - {north_m: -4457.917511, east_m: -1216.044449, speed_mps: 3.64}
vessels:
  - name: "OT_en 1"
    length_m: 14.5
    width_m: 3.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1816.230252, east_m: 844.071137, course_deg: 198.177079, speed_mps: 7.835254}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
