schema: pelorus.scenario/1
name: "ot_ing_273"
description: "generated OT_ing (seed 2002, index 273): OT_ing colregs CPA 212 m at 1407 s"
duration_s: 1650
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 333.451168, speed_mps: 4.92}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.92}
    - {north_m: 9051.094871, east_m: -4522.345147, speed_mps: 4.92}
vessels:
  - name: "OT_ing 1"
    length_m: 31.3
    width_m: 7.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4426.98505, east_m: -2366.278602, course_deg: 331.230838, speed_mps: 1.356298}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
