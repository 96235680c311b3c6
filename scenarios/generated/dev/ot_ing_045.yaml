schema: pelorus.scenario/1
name: "ot_ing_045"
description: "generated OT_ing (seed 1001, index 45): OT_ing colregs CPA 121.2 m at 508 s"
duration_s: 750
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 315.007858, speed_mps: 5.25}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.25}
    - {north_m: 4199.022271, east_m: -4197.870677, speed_mps: 5.25}
vessels:
  - name: "OT_ing 1"
    length_m: 32.6
    width_m: 6.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1627.954255, east_m: -1323.545178, course_deg: 285.813878, speed_mps: 1.350737}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
