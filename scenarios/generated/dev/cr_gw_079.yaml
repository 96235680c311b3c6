schema: pelorus.scenario/1
name: "cr_gw_079"
description: "generated CR_GW (seed 1001, index 79): CR_GW non_cooperating CPA 178.1 m at 796 s"
duration_s: 1040
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 265.832673, speed_mps: 5.44}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.44}
    - {north_m: -556.473632, east_m: -7637.353917, speed_mps: 5.44}
vessels:
  - name: "CR_GW 1"
    length_m: 27
    width_m: 6.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3833.985587, east_m: 936.983315, course_deg: 232.933494, speed_mps: 8.544153}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
