schema: pelorus.scenario/1
name: "ot_en_046"
description: "generated OT_en (seed 2002, index 46): OT_en colregs CPA 58.7 m at 411 s"
duration_s: 660
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 29.385383, speed_mps: 6.18}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.18}
    - {north_m: 5296.695638, east_m: 2982.754558, speed_mps: 6.18}
vessels:
  - name: "OT_en 1"
    length_m: 12.4
    width_m: 3.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -199.788792, east_m: -2833.485432, course_deg: 60.013801, speed_mps: 11.460847}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
