schema: pelorus.scenario/1
name: "cr_so_284"
description: "generated CR_SO (seed 2002, index 284): CR_SO non_cooperating CPA 71.6 m at 303 s"
duration_s: 550
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 88.849804, speed_mps: 5.47}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.47}
    - {north_m: 100.537381, east_m: 5007.490837, speed_mps: 5.47}
vessels:
  - name: "CR_SO 1"
    length_m: 8.9
    width_m: 1.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1768.067114, east_m: 2419.896118, course_deg: 201.839545, speed_mps: 6.365037}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
