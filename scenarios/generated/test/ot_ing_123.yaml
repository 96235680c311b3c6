schema: pelorus.scenario/1
name: "ot_ing_123"
description: "generated OT_ing (seed 2002, index 123): OT_ing colregs CPA 253.2 m at 920 s"
duration_s: 1160
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 242.519411, speed_mps: 5.07}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.07}
    - {north_m: -3636.764655, east_m: -6991.94224, speed_mps: 5.07}
vessels:
  - name: "OT_ing 1"
    length_m: 32.3
    width_m: 9.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -453.228485, east_m: -2180.334956, course_deg: 224.747838, speed_mps: 2.986248}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
