schema: pelorus.scenario/1
name: "cr_so_062"
description: "generated CR_SO (seed 2002, index 62): CR_SO colregs CPA 68.9 m at 413 s"
duration_s: 660
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 309.561939, speed_mps: 4.55}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.55}
    - {north_m: 3186.470758, east_m: -3856.995347, speed_mps: 4.55}
vessels:
  - name: "CR_SO 1"
    length_m: 27.1
    width_m: 6.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 637.961173, east_m: -2474.720633, course_deg: 63.957549, speed_mps: 2.715953}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
