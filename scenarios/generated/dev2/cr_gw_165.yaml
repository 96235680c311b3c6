schema: pelorus.scenario/1
name: "cr_gw_165"
description: "generated CR_GW (seed 3003, index 165): CR_GW non_cooperating CPA 123.7 m at 757 s"
duration_s: 1000
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 359.947349, speed_mps: 5.91}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.91}
    - {north_m: 7909.99666, east_m: -7.268791, speed_mps: 5.91}
vessels:
  - name: "CR_GW 1"
    length_m: 20.7
    width_m: 5.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2847.043959, east_m: 1562.465226, course_deg: 317.136807, speed_mps: 2.828979}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
