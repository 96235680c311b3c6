schema: pelorus.scenario/1
name: "cr_so_098"
description: "generated CR_SO (seed 2002, index 98): CR_SO colregs CPA 178.7 m at 500 s"
duration_s: 750
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 312.16169, speed_mps: 4.6}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.6}
    - {north_m: 3658.176837, east_m: -4039.831956, speed_mps: 4.6}
vessels:
  - name: "CR_SO 1"
    length_m: 25.7
    width_m: 5.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2.998706, east_m: -3166.862055, course_deg: 40.160801, speed_mps: 4.499137}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
