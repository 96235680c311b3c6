schema: pelorus.scenario/1
name: "ms_119"
description: "generated MS (seed 1001, index 119): CR_SO non_cooperating CPA 101.7 m at 480 s; CR_GW non_cooperating CPA 11 m at 742 s; CR_GW wrong_way CPA 259.6 m at 442 s"
duration_s: 990
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 329.567347, speed_mps: 4.98}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.98}
    - {north_m: 5975.39266, east_m: -3510.321153, speed_mps: 4.98}
vessels:
  - name: "CR_SO 1"
    length_m: 10.1
    width_m: 2.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 240.616312, east_m: -4438.123775, course_deg: 59.276745, speed_mps: 7.837414}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "CR_GW 2"
    length_m: 32.3
    width_m: 7.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5144.628958, east_m: 3695.270541, course_deg: 250.694936, speed_mps: 7.963796}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "CR_GW 3"
    length_m: 17.1
    width_m: 3.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3834.312973, east_m: 813.693114, course_deg: 220.285719, speed_mps: 5.84862}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
