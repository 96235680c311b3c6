schema: pelorus.scenario/1
name: "ms_059"
description: "generated MS (seed 2002, index 59): CR_GW wrong_way CPA 14.4 m at 619 s; CR_GW colregs CPA 100.5 m at 324 s; CR_GW colregs CPA 110.1 m at 766 s"
duration_s: 1010
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 201.498046, speed_mps: 6.9}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.9}
    - {north_m: -8345.027274, east_m: -3286.864889, speed_mps: 6.9}
vessels:
  - name: "CR_GW 1"
    length_m: 20.6
    width_m: 6.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1053.251883, east_m: -2894.7578, course_deg: 165.11402, speed_mps: 8.379725}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
  - name: "CR_GW 2"
    length_m: 29.2
    width_m: 9.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -499.75804, east_m: -3276.293755, course_deg: 124.283268, speed_mps: 9.20839}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_GW 3"
    length_m: 38.5
    width_m: 10.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2144.251772, east_m: -7335.608201, course_deg: 117.976816, speed_mps: 8.017039}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
