schema: pelorus.scenario/1
name: "cr_gw_297"
description: "generated CR_GW (seed 3003, index 297): CR_GW non_cooperating CPA 100.6 m at 706 s"
duration_s: 950
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 243.619929, speed_mps: 6.38}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.38}
    - {north_m: -3581.692499, east_m: -7221.578764, speed_mps: 6.38}
vessels:
  - name: "CR_GW 1"
    length_m: 36.9
    width_m: 11.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2243.107764, east_m: -4451.775124, course_deg: 175.136287, speed_mps: 6.159583}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
