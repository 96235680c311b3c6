schema: pelorus.scenario/1
name: "ms_257"
description: "generated MS (seed 2002, index 257): OT_ing colregs CPA 141.2 m at 878 s; OT_ing colregs CPA 179.7 m at 793 s; OT_ing non_cooperating CPA 240.6 m at 1358 s"
duration_s: 1600
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 85.190788, speed_mps: 4.92}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.92}
    - {north_m: 827.64925, east_m: 9837.244569, speed_mps: 4.92}
vessels:
  - name: "OT_ing 1"
    length_m: 36.7
    width_m: 10.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -276.506445, east_m: 3432.451646, course_deg: 60.192572, speed_mps: 1.139902}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_ing 2"
    length_m: 23.6
    width_m: 7.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -409.155756, east_m: 2619.44622, course_deg: 66.019538, speed_mps: 1.728924}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_ing 3"
    length_m: 35.4
    width_m: 7.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -80.651157, east_m: 4522.442123, course_deg: 79.426833, speed_mps: 1.606761}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
