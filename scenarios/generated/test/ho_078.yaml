schema: pelorus.scenario/1
name: "ho_078"
description: "generated HO (seed 2002, index 78): HO non_cooperating CPA 140.5 m at 440 s"
duration_s: 690
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 135.248671, speed_mps: 6.94}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.94}
    - {north_m: -4821.053606, east_m: 4779.386162, speed_mps: 6.94}
vessels:
  - name: "HO 1"
    length_m: 30.4
    width_m: 7.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2588.681846, east_m: 4677.40938, course_deg: 282.396993, speed_mps: 5.707593}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
