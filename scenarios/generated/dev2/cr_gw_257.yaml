schema: pelorus.scenario/1
name: "cr_gw_257"
description: "generated CR_GW (seed 3003, index 257): CR_GW colregs CPA 207.1 m at 520 s"
duration_s: 760
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 329.236638, speed_mps: 5.86}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.86}
    - {north_m: 5545.495523, east_m: -3300.974457, speed_mps: 5.86}
vessels:
  - name: "CR_GW 1"
    length_m: 19.3
    width_m: 5.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 6559.65699, east_m: 1952.357083, course_deg: 219.648533, speed_mps: 9.979179}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
