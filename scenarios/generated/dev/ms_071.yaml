schema: pelorus.scenario/1
name: "ms_071"
description: "generated MS (seed 1001, index 71): OT_en non_cooperating CPA 153.6 m at 1234 s; CR_SO non_cooperating CPA 266.5 m at 495 s; CR_SO non_cooperating CPA 62.5 m at 670 s; CR_SO wrong_way CPA 180.9 m at 614 s"
duration_s: 1480
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 68.146487, speed_mps: 6.81}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.81}
    - {north_m: 4496.150365, east_m: 11210.800209, speed_mps: 6.81}
vessels:
  - name: "OT_en 1"
    length_m: 35.4
    width_m: 8.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -655.157425, east_m: -2730.924146, course_deg: 69.454185, speed_mps: 9.076257}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "CR_SO 2"
    length_m: 15.4
    width_m: 3.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5922.380254, east_m: 3365.305507, course_deg: 180.020216, speed_mps: 9.683842}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "CR_SO 3"
    length_m: 19.2
    width_m: 4.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5879.851393, east_m: 674.503184, course_deg: 140.050133, speed_mps: 8.130762}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "CR_SO 4"
    length_m: 18.4
    width_m: 5.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4301.161623, east_m: 3219.389695, course_deg: 164.061932, speed_mps: 4.818176}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
