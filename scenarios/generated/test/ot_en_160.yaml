schema: pelorus.scenario/1
name: "ot_en_160"
description: "generated OT_en (seed 2002, index 160): OT_en colregs CPA 154.9 m at 878 s"
duration_s: 1120
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 178.269493, speed_mps: 5.58}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.58}
    - {north_m: -8245.837543, east_m: 249.125224, speed_mps: 5.58}
vessels:
  - name: "OT_en 1"
    length_m: 25.7
    width_m: 7.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1995.103253, east_m: -3585.856907, course_deg: 150.61867, speed_mps: 8.826991}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
