schema: pelorus.scenario/1
name: "ms_155"
description: "generated MS (seed 2002, index 155): CR_SO colregs CPA 81.6 m at 606 s; HO non_cooperating CPA 177.3 m at 633 s"
duration_s: 880
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 340.317881, speed_mps: 7.25}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.25}
    - {north_m: 7890.404346, east_m: -2822.396014, speed_mps: 7.25}
vessels:
  - name: "CR_SO 1"
    length_m: 18.6
    width_m: 6.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4386.142621, east_m: -4836.614247, course_deg: 93.153954, speed_mps: 5.636685}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "HO 2"
    length_m: 26
    width_m: 5.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 6981.650956, east_m: -3466.77024, course_deg: 147.245452, speed_mps: 5.145358}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
