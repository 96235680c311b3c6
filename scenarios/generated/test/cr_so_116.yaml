schema: pelorus.scenario/1
name: "cr_so_116"
description: "generated CR_SO (seed 2002, index 116): CR_SO colregs CPA 253.7 m at 578 s"
duration_s: 820
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 75.809621, speed_mps: 3.53}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.53}
    - {north_m: 1199.884743, east_m: 4745.248757, speed_mps: 3.53}
vessels:
  - name: "CR_SO 1"
    length_m: 25.4
    width_m: 7.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2742.984163, east_m: 2536.91617, course_deg: 199.608814, speed_mps: 3.781136}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
