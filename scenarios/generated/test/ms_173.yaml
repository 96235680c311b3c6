schema: pelorus.scenario/1
name: "ms_173"
description: "generated MS (seed 2002, index 173): HO non_cooperating CPA 128.3 m at 695 s; OT_ing non_cooperating CPA 194.3 m at 1081 s; OT_en colregs CPA 152.4 m at 1346 s; CR_SO non_cooperating CPA 124.4 m at 788 s"
duration_s: 1590
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 50.3828, speed_mps: 5.02}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.02}
    - {north_m: 6364.947401, east_m: 7689.198646, speed_mps: 5.02}
vessels:
  - name: "HO 1"
    length_m: 36.7
    width_m: 11.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3867.119314, east_m: 5889.104821, course_deg: 240.802356, speed_mps: 5.161348}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "OT_ing 2"
    length_m: 21.5
    width_m: 4.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1251.727711, east_m: 2947.354452, course_deg: 26.012604, speed_mps: 2.46155}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "OT_en 3"
    length_m: 20.7
    width_m: 5.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 655.03664, east_m: -4292.517087, course_deg: 69.699088, speed_mps: 7.502173}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_SO 4"
    length_m: 18.3
    width_m: 6.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3447.164459, east_m: -310.776694, course_deg: 106.096341, speed_mps: 4.271387}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
