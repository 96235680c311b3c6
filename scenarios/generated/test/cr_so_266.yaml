schema: pelorus.scenario/1
name: "cr_so_266"
description: "generated CR_SO (seed 2002, index 266): CR_SO colregs CPA 158.7 m at 596 s"
duration_s: 840
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 343.433856, speed_mps: 4.57}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.57}
    - {north_m: 5596.438547, east_m: -1664.770564, speed_mps: 4.57}
vessels:
  - name: "CR_SO 1"
    length_m: 30.7
    width_m: 8.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1183.977017, east_m: -2954.608232, course_deg: 54.733668, speed_mps: 4.581915}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
