schema: pelorus.scenario/1
name: "ot_en_292"
description: "generated OT_en (seed 2002, index 292): OT_en colregs CPA 135.9 m at 1285 s"
duration_s: 1530
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 139.418297, speed_mps: 6.29}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.29}
    - {north_m: -8827.957029, east_m: 7561.585574, speed_mps: 6.29}
vessels:
  - name: "OT_en 1"
    length_m: 13.9
    width_m: 4.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3464.505858, east_m: 155.557675, course_deg: 151.39188, speed_mps: 8.513749}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
