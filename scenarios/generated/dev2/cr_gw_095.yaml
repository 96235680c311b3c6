schema: pelorus.scenario/1
name: "cr_gw_095"
description: "generated CR_GW (seed 3003, index 95): CR_GW non_cooperating CPA 96.7 m at 351 s"
duration_s: 600
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 1.369406, speed_mps: 5.36}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.36}
    - {north_m: 5214.510275, east_m: 124.653897, speed_mps: 5.36}
vessels:
  - name: "CR_GW 1"
    length_m: 18.6
    width_m: 5.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3222.713362, east_m: 1637.107356, course_deg: 232.35051, speed_mps: 6.02853}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
