schema: pelorus.scenario/1
name: "cr_gw_155"
description: "generated CR_GW (seed 3003, index 155): CR_GW non_cooperating CPA 29.6 m at 787 s"
duration_s: 1030
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 74.537882, speed_mps: 5.11}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.11}
    - {north_m: 1936.404446, east_m: 7000.418895, speed_mps: 5.11}
vessels:
  - name: "CR_GW 1"
    length_m: 27.9
    width_m: 9.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3780.858229, east_m: 2186.455191, course_deg: 18.97931, speed_mps: 6.501043}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
