schema: pelorus.scenario/1
name: "cr_so_146"
description: "generated CR_SO (seed 2002, index 146): CR_SO colregs CPA 127.5 m at 806 s"
duration_s: 1050
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 175.49216, speed_mps: 3.92}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.92}
    - {north_m: -6097.080696, east_m: 480.690113, speed_mps: 3.92}
vessels:
  - name: "CR_SO 1"
    length_m: 6.5
    width_m: 1.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1054.655672, east_m: 4458.406277, course_deg: 242.345793, speed_mps: 5.933951}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
