schema: pelorus.scenario/1
name: "cr_gw_229"
description: "generated CR_GW (seed 2002, index 229): CR_GW non_cooperating CPA 119.2 m at 571 s"
duration_s: 820
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 262.205884, speed_mps: 4.68}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.68}
    - {north_m: -791.659273, east_m: -5783.670924, speed_mps: 4.68}
vessels:
  - name: "CR_GW 1"
    length_m: 13.2
    width_m: 2.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3382.446504, east_m: -4222.519703, course_deg: 158.636961, speed_mps: 7.219272}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
