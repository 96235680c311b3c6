schema: pelorus.scenario/1
name: "ot_ing_003"
description: "generated OT_ing (seed 2002, index 3): OT_ing colregs CPA 85.3 m at 1069 s"
duration_s: 1310
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 17.62771, speed_mps: 4.52}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.52}
    - {north_m: 7549.254676, east_m: 2398.783709, speed_mps: 4.52}
vessels:
  - name: "OT_ing 1"
    length_m: 35.4
    width_m: 10.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3572.554376, east_m: 603.443671, course_deg: 42.770208, speed_mps: 1.300868}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
