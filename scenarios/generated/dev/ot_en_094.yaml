schema: pelorus.scenario/1
name: "ot_en_094"
description: "generated OT_en (seed 1001, index 94): OT_en colregs CPA 7.6 m at 517 s"
duration_s: 760
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 320.226006, speed_mps: 3.58}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.58}
    - {north_m: 3628.284042, east_m: -3020.183364, speed_mps: 3.58}
vessels:
  - name: "OT_en 1"
    length_m: 39.3
    width_m: 11.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -956.421591, east_m: 2668.433672, course_deg: 301.786766, speed_mps: 8.762676}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
