schema: pelorus.scenario/1
name: "ho_084"
description: "generated HO (seed 3003, index 84): HO colregs CPA 258 m at 750 s"
duration_s: 1000
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 285.769621, speed_mps: 4.91}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.91}
    - {north_m: 1877.930888, east_m: -6649.922976, speed_mps: 4.91}
vessels:
  - name: "HO 1"
    length_m: 6.6
    width_m: 2.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3230.231594, east_m: -7068.06506, course_deg: 118.796215, speed_mps: 5.508299}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
