schema: pelorus.scenario/1
name: "cr_gw_043"
description: "generated CR_GW (seed 1001, index 43): CR_GW non_cooperating CPA 167 m at 874 s"
duration_s: 1120
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 253.607949, speed_mps: 4.95}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.95}
    - {north_m: -2128.979888, east_m: -7237.36006, speed_mps: 4.95}
vessels:
  - name: "CR_GW 1"
    length_m: 23.7
    width_m: 7.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2126.910424, east_m: -3395.55388, course_deg: 193.714282, speed_mps: 4.10419}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
