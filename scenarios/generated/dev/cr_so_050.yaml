schema: pelorus.scenario/1
name: "cr_so_050"
description: "generated CR_SO (seed 1001, index 50): CR_SO colregs CPA 276.3 m at 434 s"
duration_s: 680
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 51.578127, speed_mps: 3.09}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.09}
    - {north_m: 2548.678089, east_m: 3213.110866, speed_mps: 3.09}
vessels:
  - name: "CR_SO 1"
    length_m: 29.2
    width_m: 8.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2337.291452, east_m: -157.401979, course_deg: 147.978993, speed_mps: 4.050576}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
