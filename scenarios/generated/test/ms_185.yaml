schema: pelorus.scenario/1
name: "ms_185"
description: "generated MS (seed 2002, index 185): OT_en colregs CPA 9.4 m at 1496 s; CR_SO colregs CPA 46.2 m at 361 s; CR_SO colregs CPA 154.1 m at 433 s; CR_GW non_cooperating CPA 99.3 m at 580 s"
duration_s: 1740
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 112.120805, speed_mps: 6.49}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.49}
    - {north_m: -5005.470452, east_m: 12314.157718, speed_mps: 6.49}
vessels:
  - name: "OT_en 1"
    length_m: 23.8
    width_m: 5.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 6059.633036, east_m: -1667.295869, course_deg: 132.310663, speed_mps: 9.645412}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_SO 2"
    length_m: 22.6
    width_m: 5.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 329.197938, east_m: 2264.082375, course_deg: 184.934225, speed_mps: 3.241146}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_SO 3"
    length_m: 36.6
    width_m: 7.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 192.536145, east_m: 3900.796656, course_deg: 229.889803, speed_mps: 3.931337}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_GW 4"
    length_m: 6.9
    width_m: 2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2522.239504, east_m: 4073.314482, course_deg: 327.930256, speed_mps: 2.077791}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
