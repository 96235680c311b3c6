schema: pelorus.scenario/1
name: "ms_017"
description: "generated MS (seed 1001, index 17): CR_SO colregs CPA 5.4 m at 687 s; CR_SO colregs CPA 95.8 m at 649 s"
duration_s: 930
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 164.153506, speed_mps: 3.39}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.39}
    - {north_m: -4956.880555, east_m: 1407.001226, speed_mps: 3.39}
vessels:
  - name: "CR_SO 1"
    length_m: 14
    width_m: 4.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2308.467493, east_m: 2251.72598, course_deg: 272.222999, speed_mps: 2.357238}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_SO 2"
    length_m: 29.1
    width_m: 6.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -410.612895, east_m: 2988.634094, course_deg: 233.1161, speed_mps: 4.623402}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
