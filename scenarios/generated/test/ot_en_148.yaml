schema: pelorus.scenario/1
name: "ot_en_148"
description: "generated OT_en (seed 2002, index 148): OT_en colregs CPA 10.3 m at 1413 s"
duration_s: 1660
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 31.991098, speed_mps: 5}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5}
    - {north_m: 8735.743273, east_m: 5456.811291, speed_mps: 5}
vessels:
  - name: "OT_en 1"
    length_m: 31.3
    width_m: 7.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 685.401644, east_m: -4684.586317, course_deg: 57.844417, speed_mps: 7.043058}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
