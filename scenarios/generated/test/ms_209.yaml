schema: pelorus.scenario/1
name: "ms_209"
description: "generated MS (seed 2002, index 209): OT_ing colregs CPA 180 m at 1012 s; CR_SO non_cooperating CPA 91.4 m at 429 s; CR_SO colregs CPA 109.5 m at 384 s"
duration_s: 1260
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 34.487372, speed_mps: 5.19}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.19}
    - {north_m: 7038.609068, east_m: 4835.21817, speed_mps: 5.19}
vessels:
  - name: "OT_ing 1"
    length_m: 37.1
    width_m: 12.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2254.756131, east_m: 443.337626, course_deg: 48.005383, speed_mps: 3.133794}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_SO 2"
    length_m: 21
    width_m: 6.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3457.656118, east_m: -782.489813, course_deg: 126.924356, speed_mps: 6.217936}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "CR_SO 3"
    length_m: 12.8
    width_m: 2.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2679.086475, east_m: 1223.461792, course_deg: 179.723461, speed_mps: 2.814058}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
