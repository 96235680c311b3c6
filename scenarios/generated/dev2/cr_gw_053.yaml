schema: pelorus.scenario/1
name: "cr_gw_053"
description: "generated CR_GW (seed 3003, index 53): CR_GW non_cooperating CPA 81.6 m at 804 s"
duration_s: 1050
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 333.368508, speed_mps: 4.09}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.09}
    - {north_m: 5626.703864, east_m: -2821.512693, speed_mps: 4.09}
vessels:
  - name: "CR_GW 1"
    length_m: 10.7
    width_m: 3.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3756.744241, east_m: 2820.710597, course_deg: 259.996528, speed_mps: 5.507521}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
