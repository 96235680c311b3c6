schema: pelorus.scenario/1
name: "cr_gw_235"
description: "generated CR_GW (seed 3003, index 235): CR_GW colregs CPA 153.4 m at 538 s"
duration_s: 780
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 101.0863, speed_mps: 6.16}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.16}
    - {north_m: -1308.476779, east_m: 6677.813382, speed_mps: 6.16}
vessels:
  - name: "CR_GW 1"
    length_m: 6.7
    width_m: 1.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4064.964186, east_m: 375.529176, course_deg: 41.386828, speed_mps: 8.517885}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
