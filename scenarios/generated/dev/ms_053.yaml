schema: pelorus.scenario/1
name: "ms_053"
description: "generated MS (seed 1001, index 53): CR_GW colregs CPA 59.2 m at 689 s; CR_SO colregs CPA 188.7 m at 365 s; CR_SO colregs CPA 102.1 m at 319 s; CR_GW colregs CPA 200.2 m at 412 s"
duration_s: 930
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 199.778247, speed_mps: 6.11}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.11}
    - {north_m: -7229.115799, east_m: -2599.541894, speed_mps: 6.11}
vessels:
  - name: "CR_GW 1"
    length_m: 29.9
    width_m: 7.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4580.43004, east_m: -5922.632075, course_deg: 82.80967, speed_mps: 6.633096}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_SO 2"
    length_m: 34.2
    width_m: 10.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5408.694023, east_m: 1361.815843, course_deg: 324.787196, speed_mps: 10.913066}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_SO 3"
    length_m: 9
    width_m: 1.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2552.316954, east_m: -34.238885, course_deg: 314.417808, speed_mps: 3.191993}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_GW 4"
    length_m: 39.2
    width_m: 9.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1207.328881, east_m: -2903.009445, course_deg: 148.019763, speed_mps: 9.689297}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
