schema: pelorus.scenario/1
name: "cr_so_080"
description: "generated CR_SO (seed 2002, index 80): CR_SO non_cooperating CPA 51.4 m at 353 s"
duration_s: 600
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 277.941462, speed_mps: 4.73}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.73}
    - {north_m: 668.4243, east_m: -4791.602337, speed_mps: 4.73}
vessels:
  - name: "CR_SO 1"
    length_m: 33.2
    width_m: 8.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1916.145621, east_m: -1704.382894, course_deg: 0.333706, speed_mps: 6.179889}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
