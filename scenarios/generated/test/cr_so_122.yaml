schema: pelorus.scenario/1
name: "cr_so_122"
description: "generated CR_SO (seed 2002, index 122): CR_SO colregs CPA 249.8 m at 644 s"
duration_s: 890
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 276.368024, speed_mps: 6.42}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.42}
    - {north_m: 855.570842, east_m: -7666.205644, speed_mps: 6.42}
vessels:
  - name: "CR_SO 1"
    length_m: 23.7
    width_m: 5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2152.567033, east_m: -4343.687139, course_deg: 8.039938, speed_mps: 3.73718}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
