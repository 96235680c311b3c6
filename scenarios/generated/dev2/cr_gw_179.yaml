schema: pelorus.scenario/1
name: "cr_gw_179"
description: "generated CR_GW (seed 3003, index 179): CR_GW colregs CPA 251.9 m at 497 s"
duration_s: 740
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 291.418711, speed_mps: 7.16}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.16}
    - {north_m: 2665.235741, east_m: -6794.347725, speed_mps: 7.16}
vessels:
  - name: "CR_GW 1"
    length_m: 24.6
    width_m: 6.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3521.920916, east_m: -556.360415, course_deg: 229.233672, speed_mps: 6.671215}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
