schema: pelorus.scenario/1
name: "cr_so_038"
description: "generated CR_SO (seed 2002, index 38): CR_SO non_cooperating CPA 86.6 m at 557 s"
duration_s: 800
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 137.841336, speed_mps: 5.14}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.14}
    - {north_m: -4530.758436, east_m: 4102.288629, speed_mps: 5.14}
vessels:
  - name: "CR_SO 1"
    length_m: 13.1
    width_m: 4.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2008.891323, east_m: 3260.118406, course_deg: 262.228678, speed_mps: 2.503387}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
