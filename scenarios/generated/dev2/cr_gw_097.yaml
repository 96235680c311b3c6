schema: pelorus.scenario/1
name: "cr_gw_097"
description: "generated CR_GW (seed 3003, index 97): CR_GW non_cooperating CPA 191.2 m at 373 s"
duration_s: 620
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 76.172687, speed_mps: 3.7}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.7}
    - {north_m: 1026.250406, east_m: 4169.56186, speed_mps: 3.7}
vessels:
  - name: "CR_GW 1"
    length_m: 27.1
    width_m: 7.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1236.153932, east_m: 2412.615914, course_deg: 320.453013, speed_mps: 4.833664}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
