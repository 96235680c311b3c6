schema: pelorus.scenario/1
name: "cr_gw_061"
description: "generated CR_GW (seed 1001, index 61): CR_GW colregs CPA 85.5 m at 398 s"
duration_s: 640
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 45.303531, speed_mps: 6.96}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.96}
    - {north_m: 4539.708062, east_m: 4588.06387, speed_mps: 6.96}
vessels:
  - name: "CR_GW 1"
    length_m: 11.3
    width_m: 2.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1987.078922, east_m: 3070.952346, course_deg: 264.129416, speed_mps: 2.657121}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
