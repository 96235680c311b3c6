schema: pelorus.scenario/1
name: "cr_so_260"
description: "generated CR_SO (seed 2002, index 260): CR_SO colregs CPA 83.8 m at 807 s"
duration_s: 1050
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 83.433872, speed_mps: 3.91}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.91}
    - {north_m: 698.163108, east_m: 6065.451222, speed_mps: 3.91}
vessels:
  - name: "CR_SO 1"
    length_m: 8.1
    width_m: 2.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2518.728689, east_m: 4509.974294, course_deg: 214.207017, speed_mps: 3.124972}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
