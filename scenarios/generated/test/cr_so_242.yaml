schema: pelorus.scenario/1
name: "cr_so_242"
description: "generated CR_SO (seed 2002, index 242): CR_SO colregs CPA 76 m at 345 s"
duration_s: 590
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 44.27168, speed_mps: 6.12}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.12}
    - {north_m: 4017.545177, east_m: 3916.683213, speed_mps: 6.12}
vessels:
  - name: "CR_SO 1"
    length_m: 15.7
    width_m: 4.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2828.887379, east_m: 1612.068874, course_deg: 183.048613, speed_mps: 3.932421}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
