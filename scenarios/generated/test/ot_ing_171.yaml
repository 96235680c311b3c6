schema: pelorus.scenario/1
name: "ot_ing_171"
description: "generated OT_ing (seed 2002, index 171): OT_ing colregs CPA 83 m at 810 s"
duration_s: 1060
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 40.416082, speed_mps: 3.69}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.69}
    - {north_m: 4500.682012, east_m: 3832.559378, speed_mps: 3.69}
vessels:
  - name: "OT_ing 1"
    length_m: 21.9
    width_m: 4.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1517.440289, east_m: 1368.756283, course_deg: 41.90602, speed_mps: 1.170174}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
