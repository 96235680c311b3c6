schema: pelorus.scenario/1
name: "cr_so_080"
description: "generated CR_SO (seed 1001, index 80): CR_SO colregs CPA 4.5 m at 450 s"
duration_s: 700
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 350.62672, speed_mps: 5.85}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.85}
    - {north_m: 6013.620906, east_m: -992.667414, speed_mps: 5.85}
vessels:
  - name: "CR_SO 1"
    length_m: 10.7
    width_m: 2.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4929.138932, east_m: -4414.5731, course_deg: 120.253247, speed_mps: 10.252717}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
