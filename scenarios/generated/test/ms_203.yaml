schema: pelorus.scenario/1
name: "ms_203"
description: "generated MS (seed 2002, index 203): OT_ing colregs CPA 213.9 m at 678 s; OT_en non_cooperating CPA 235.2 m at 324 s"
duration_s: 920
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 245.023308, speed_mps: 4.87}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.87}
    - {north_m: -2736.345959, east_m: -5874.350598, speed_mps: 4.87}
vessels:
  - name: "OT_ing 1"
    length_m: 26.3
    width_m: 5.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1281.816595, east_m: -2185.69283, course_deg: 246.870485, speed_mps: 1.148389}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_en 2"
    length_m: 19.6
    width_m: 4.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2214.661036, east_m: 1118.494266, course_deg: 224.923038, speed_mps: 12.006924}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
