schema: pelorus.scenario/1
name: "ms_293"
description: "generated MS (seed 2002, index 293): CR_SO colregs CPA 163.1 m at 653 s; OT_ing colregs CPA 12.6 m at 1254 s"
duration_s: 1500
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 200.19188, speed_mps: 4.08}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.08}
    - {north_m: -7620.960637, east_m: -2802.741332, speed_mps: 4.08}
vessels:
  - name: "CR_SO 1"
    length_m: 38.9
    width_m: 12.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4782.67731, east_m: -464.585902, course_deg: 344.908988, speed_mps: 3.634061}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_ing 2"
    length_m: 14.3
    width_m: 3.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3323.730227, east_m: -2142.519283, course_deg: 166.009491, speed_mps: 1.208635}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
