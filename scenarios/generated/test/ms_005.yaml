schema: pelorus.scenario/1
name: "ms_005"
description: "generated MS (seed 2002, index 5): OT_ing colregs CPA 261.4 m at 1341 s; HO non_cooperating CPA 77.5 m at 566 s; OT_en colregs CPA 74.8 m at 1358 s; OT_ing colregs CPA 143.2 m at 976 s"
duration_s: 1600
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 242.692588, speed_mps: 4.45}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.45}
    - {north_m: -4183.932361, east_m: -8103.647944, speed_mps: 4.45}
vessels:
  - name: "OT_ing 1"
    length_m: 20
    width_m: 5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2064.258382, east_m: -3913.193249, course_deg: 234.570222, speed_mps: 1.1724}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "HO 2"
    length_m: 13.3
    width_m: 3.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1762.368462, east_m: -3002.392821, course_deg: 56.10012, speed_mps: 1.711717}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "OT_en 3"
    length_m: 30.1
    width_m: 9.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3577.055118, east_m: 5204.25751, course_deg: 239.363566, speed_mps: 9.083995}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_ing 4"
    length_m: 37.3
    width_m: 8.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1343.234888, east_m: -2304.063417, course_deg: 252.042874, speed_mps: 1.759305}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
