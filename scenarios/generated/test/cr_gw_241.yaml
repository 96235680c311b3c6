schema: pelorus.scenario/1
name: "cr_gw_241"
description: "generated CR_GW (seed 2002, index 241): CR_GW non_cooperating CPA 27.6 m at 650 s"
duration_s: 900
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 7.693688, speed_mps: 6.2}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.2}
    - {north_m: 7511.76449, east_m: 1014.787782, speed_mps: 6.2}
vessels:
  - name: "CR_GW 1"
    length_m: 24
    width_m: 8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2444.27811, east_m: 6844.590593, course_deg: 283.628446, speed_mps: 9.958641}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
