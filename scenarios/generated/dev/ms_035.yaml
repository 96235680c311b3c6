schema: pelorus.scenario/1
name: "ms_035"
description: "generated MS (seed 1001, index 35): CR_SO colregs CPA 197.6 m at 416 s; CR_SO colregs CPA 39 m at 309 s; HO colregs CPA 95.7 m at 422 s"
duration_s: 670
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 113.371848, speed_mps: 6.17}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.17}
    - {north_m: -2433.299161, east_m: 5630.61137, speed_mps: 6.17}
vessels:
  - name: "CR_SO 1"
    length_m: 26.3
    width_m: 7.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 798.653768, east_m: 2412.877965, course_deg: 179.359831, speed_mps: 4.80308}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_SO 2"
    length_m: 10.1
    width_m: 3.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1326.436395, east_m: 4290.950957, course_deg: 229.995709, speed_mps: 10.664525}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "HO 3"
    length_m: 10.1
    width_m: 2.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3616.846269, east_m: 4684.965688, course_deg: 319.955416, speed_mps: 8.224896}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
