schema: pelorus.scenario/1
name: "ms_029"
description: "generated MS (seed 1001, index 29): OT_en colregs CPA 60.9 m at 878 s; OT_ing non_cooperating CPA 24.5 m at 1256 s; CR_GW colregs CPA 253.7 m at 800 s; CR_SO colregs CPA 243.1 m at 784 s"
duration_s: 1500
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 102.608742, speed_mps: 3}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3}
    - {north_m: -1418.898971, east_m: 6343.242523, speed_mps: 3}
vessels:
  - name: "OT_en 1"
    length_m: 6.2
    width_m: 1.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2183.095889, east_m: -665.552873, course_deg: 129.74747, speed_mps: 4.879564}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_ing 2"
    length_m: 38.7
    width_m: 13.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 351.65809, east_m: 2292.924431, course_deg: 129.802226, speed_mps: 1.430354}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "CR_GW 3"
    length_m: 6.2
    width_m: 1.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2343.855861, east_m: 2160.620802, course_deg: 10.896634, speed_mps: 2.516852}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_SO 4"
    length_m: 24.1
    width_m: 6.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3127.411878, east_m: 2761.338276, course_deg: 190.415869, speed_mps: 4.498299}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
