schema: pelorus.scenario/1
name: "ot_ing_105"
description: "generated OT_ing (seed 1001, index 105): OT_ing colregs CPA 255.2 m at 760 s"
duration_s: 1010
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 155.756905, speed_mps: 7.62}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.62}
    - {north_m: -8841.107031, east_m: 3981.346621, speed_mps: 7.62}
vessels:
  - name: "OT_ing 1"
    length_m: 12.1
    width_m: 2.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4759.100283, east_m: 990.644244, course_deg: 106.41433, speed_mps: 2.248933}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
