schema: pelorus.scenario/1
name: "cr_gw_081"
description: "generated CR_GW (seed 3003, index 81): CR_GW non_cooperating CPA 276.3 m at 365 s"
duration_s: 610
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 260.591291, speed_mps: 5.23}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.23}
    - {north_m: -848.489048, east_m: -5120.476582, speed_mps: 5.23}
vessels:
  - name: "CR_GW 1"
    length_m: 29
    width_m: 8.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2732.710869, east_m: -1253.026516, course_deg: 195.872883, speed_mps: 8.929615}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
