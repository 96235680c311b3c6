schema: pelorus.scenario/1
name: "cr_so_074"
description: "generated CR_SO (seed 2002, index 74): CR_SO colregs CPA 265.6 m at 446 s"
duration_s: 690
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 74.263074, speed_mps: 5.44}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.44}
    - {north_m: 1560.496154, east_m: 5537.93867, speed_mps: 5.44}
vessels:
  - name: "CR_SO 1"
    length_m: 29.1
    width_m: 8.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2171.794173, east_m: 4076.418144, course_deg: 222.655713, speed_mps: 5.30951}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
