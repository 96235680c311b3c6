schema: pelorus.scenario/1
name: "ot_en_058"
description: "generated OT_en (seed 1001, index 58): OT_en colregs CPA 3.4 m at 1111 s"
duration_s: 1360
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 147.929783, speed_mps: 7.37}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.37}
    - {north_m: -10188.43606, east_m: 6383.816169, speed_mps: 7.37}
vessels:
  - name: "OT_en 1"
    length_m: 32.1
    width_m: 8.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 6568.302686, east_m: 4058.490282, course_deg: 178.763054, speed_mps: 12.162249}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
