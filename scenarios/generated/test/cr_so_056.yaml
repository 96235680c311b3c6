schema: pelorus.scenario/1
name: "cr_so_056"
description: "generated CR_SO (seed 2002, index 56): CR_SO colregs CPA 165.7 m at 727 s"
duration_s: 970
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 270.406448, speed_mps: 3.16}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.16}
    - {north_m: 35.931503, east_m: -5065.072553, speed_mps: 3.16}
vessels:
  - name: "CR_SO 1"
    length_m: 36
    width_m: 12.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3574.333245, east_m: -3026.842562, course_deg: 9.201425, speed_mps: 5.143762}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
