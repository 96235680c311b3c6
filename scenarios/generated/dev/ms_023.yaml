schema: pelorus.scenario/1
name: "ms_023"
description: "generated MS (seed 1001, index 23): CR_SO colregs CPA 144.4 m at 343 s; OT_ing colregs CPA 97.4 m at 530 s; CR_GW non_cooperating CPA 214.6 m at 330 s; OT_ing colregs CPA 163.5 m at 479 s"
duration_s: 770
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 202.443503, speed_mps: 7.54}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.54}
    - {north_m: -7214.560854, east_m: -2980.037806, speed_mps: 7.54}
vessels:
  - name: "CR_SO 1"
    length_m: 38.7
    width_m: 7.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5965.313498, east_m: -127.725696, course_deg: 348.641405, speed_mps: 10.593773}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_ing 2"
    length_m: 9.5
    width_m: 2.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2520.91915, east_m: -1516.785974, course_deg: 176.54247, speed_mps: 2.313419}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_GW 3"
    length_m: 37.8
    width_m: 10.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1235.896995, east_m: -2207.501163, course_deg: 127.84061, speed_mps: 4.370946}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "OT_ing 4"
    length_m: 15.4
    width_m: 4.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2451.62629, east_m: -642.71981, course_deg: 226.365004, speed_mps: 2.585842}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
