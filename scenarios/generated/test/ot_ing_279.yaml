schema: pelorus.scenario/1
name: "ot_ing_279"
description: "generated OT_ing (seed 2002, index 279): OT_ing colregs CPA 187.5 m at 1430 s"
duration_s: 1680
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 270.490503, speed_mps: 3.02}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.02}
    - {north_m: 60.55565, east_m: -7073.340793, speed_mps: 3.02}
vessels:
  - name: "OT_ing 1"
    length_m: 13.3
    width_m: 4.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -570.752387, east_m: -2685.748979, course_deg: 295.071535, speed_mps: 1.300335}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
