schema: pelorus.scenario/1
name: "ms_083"
description: "generated MS (seed 1001, index 83): CR_GW colregs CPA 77.7 m at 602 s; OT_en non_cooperating CPA 166 m at 754 s; OT_ing colregs CPA 7.2 m at 969 s"
duration_s: 1210
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 38.011188, speed_mps: 4.87}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.87}
    - {north_m: 6218.583499, east_m: 4860.445715, speed_mps: 4.87}
vessels:
  - name: "CR_GW 1"
    length_m: 39
    width_m: 9.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2812.706373, east_m: 3192.641336, course_deg: 252.903942, speed_mps: 2.493723}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_en 2"
    length_m: 24.5
    width_m: 5.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2197.295413, east_m: -2249.681593, course_deg: 40.149054, speed_mps: 9.02845}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "OT_ing 3"
    length_m: 17.6
    width_m: 4.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1940.675187, east_m: 2714.011072, course_deg: 6.018607, speed_mps: 1.850616}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
