schema: pelorus.scenario/1
name: "ot_en_022"
description: "generated OT_en (seed 2002, index 22): OT_en colregs CPA 119.5 m at 1227 s"
duration_s: 1470
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 201.667266, speed_mps: 6.69}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.69}
    - {north_m: -10998.131725, east_m: -4369.411293, speed_mps: 6.69}
vessels:
  - name: "OT_en 1"
    length_m: 16.2
    width_m: 3.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5831.868976, east_m: 2867.036, course_deg: 203.195658, speed_mps: 11.982041}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
