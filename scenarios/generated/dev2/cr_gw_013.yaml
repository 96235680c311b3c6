schema: pelorus.scenario/1
name: "cr_gw_013"
description: "generated CR_GW (seed 3003, index 13): CR_GW non_cooperating CPA 132.7 m at 627 s"
duration_s: 870
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 97.839446, speed_mps: 5.76}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.76}
    - {north_m: -956.311104, east_m: 6945.674518, speed_mps: 5.76}
vessels:
  - name: "CR_GW 1"
    length_m: 10.2
    width_m: 3.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2368.200027, east_m: 3918.514776, course_deg: 347.000164, speed_mps: 2.881254}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
