schema: pelorus.scenario/1
name: "cr_gw_205"
description: "generated CR_GW (seed 2002, index 205): CR_GW colregs CPA 175.3 m at 452 s"
duration_s: 700
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 87.213354, speed_mps: 6.31}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.31}
    - {north_m: 311.975127, east_m: 6409.41187, speed_mps: 6.31}
vessels:
  - name: "CR_GW 1"
    length_m: 26.3
    width_m: 5.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -833.60867, east_m: 3226.474269, course_deg: 332.672081, speed_mps: 1.993972}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
