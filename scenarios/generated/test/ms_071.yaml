schema: pelorus.scenario/1
name: "ms_071"
description: "generated MS (seed 2002, index 71): OT_ing wrong_way CPA 28.2 m at 709 s; CR_SO non_cooperating CPA 183.1 m at 660 s; CR_SO non_cooperating CPA 211.9 m at 348 s"
duration_s: 950
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 41.754887, speed_mps: 7.31}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.31}
    - {north_m: 6672.602113, east_m: 5956.547766, speed_mps: 7.31}
vessels:
  - name: "OT_ing 1"
    length_m: 15.1
    width_m: 5.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2941.57804, east_m: 2777.620592, course_deg: 34.68669, speed_mps: 1.620351}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
  - name: "CR_SO 2"
    length_m: 10.6
    width_m: 2.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5097.344872, east_m: 16.408223, course_deg: 116.268839, speed_mps: 5.092135}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "CR_SO 3"
    length_m: 15.6
    width_m: 4.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3952.087994, east_m: -1544.686562, course_deg: 119.792618, speed_mps: 11.358942}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
