schema: pelorus.scenario/1
name: "cr_so_116"
description: "generated CR_SO (seed 1001, index 116): CR_SO colregs CPA 101.7 m at 567 s"
duration_s: 810
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 47.327025, speed_mps: 3.44}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.44}
    - {north_m: 3244.283905, east_m: 3519.125872, speed_mps: 3.44}
vessels:
  - name: "CR_SO 1"
    length_m: 28
    width_m: 8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2056.850785, east_m: -45.604515, course_deg: 117.927751, speed_mps: 2.75072}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
