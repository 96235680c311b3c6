schema: pelorus.scenario/1
name: "cr_so_050"
description: "generated CR_SO (seed 2002, index 50): CR_SO non_cooperating CPA 258.9 m at 614 s"
duration_s: 860
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 19.241995, speed_mps: 5.02}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.02}
    - {north_m: 5964.290098, east_m: 2081.888439, speed_mps: 5.02}
vessels:
  - name: "CR_SO 1"
    length_m: 7.5
    width_m: 2.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2897.355954, east_m: -3082.992422, course_deg: 92.423111, speed_mps: 6.375463}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
