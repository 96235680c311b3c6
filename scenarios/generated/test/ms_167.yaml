schema: pelorus.scenario/1
name: "ms_167"
description: "generated MS (seed 2002, index 167): OT_ing non_cooperating CPA 241.5 m at 1341 s; CR_SO colregs CPA 37.7 m at 887 s; CR_SO colregs CPA 189.2 m at 607 s; OT_ing colregs CPA 56.8 m at 1093 s"
duration_s: 1590
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 21.489206, speed_mps: 6.85}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.85}
    - {north_m: 11995.367986, east_m: 4722.490776, speed_mps: 6.85}
vessels:
  - name: "OT_ing 1"
    length_m: 10.1
    width_m: 3.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 6374.25772, east_m: 737.465955, course_deg: 47.255388, speed_mps: 2.42531}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "CR_SO 2"
    length_m: 13.6
    width_m: 4.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 6505.41655, east_m: -3943.112076, course_deg: 97.670926, speed_mps: 7.056439}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_SO 3"
    length_m: 11.4
    width_m: 2.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3335.097408, east_m: -1319.628898, course_deg: 78.471929, speed_mps: 5.067291}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_ing 4"
    length_m: 27.2
    width_m: 6.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4415.831041, east_m: 2434.480521, course_deg: 8.086511, speed_mps: 2.333061}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
