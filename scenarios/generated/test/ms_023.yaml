schema: pelorus.scenario/1
name: "ms_023"
description: "generated MS (seed 2002, index 23): CR_GW colregs CPA 83.2 m at 538 s; CR_SO colregs CPA 35 m at 600 s"
duration_s: 840
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 129.708577, speed_mps: 6.06}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.06}
    - {north_m: -4529.935955, east_m: 5454.67253, speed_mps: 6.06}
vessels:
  - name: "CR_GW 1"
    length_m: 17.4
    width_m: 6.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -6064.639626, east_m: -295.684337, course_deg: 34.329907, speed_mps: 8.967077}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_SO 2"
    length_m: 28.7
    width_m: 8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3314.16143, east_m: 1336.324358, course_deg: 165.199535, speed_mps: 9.741424}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
