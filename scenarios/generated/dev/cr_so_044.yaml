schema: pelorus.scenario/1
name: "cr_so_044"
description: "generated CR_SO (seed 1001, index 44): CR_SO non_cooperating CPA 258.8 m at 365 s"
duration_s: 610
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 61.071673, speed_mps: 5.79}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.79}
    - {north_m: 2675.863873, east_m: 4841.659854, speed_mps: 5.79}
vessels:
  - name: "CR_SO 1"
    length_m: 36.2
    width_m: 9.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2058.657025, east_m: -1182.219451, course_deg: 112.180879, speed_mps: 8.267944}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
