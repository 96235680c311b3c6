schema: pelorus.scenario/1
name: "cr_gw_199"
description: "generated CR_GW (seed 3003, index 199): CR_GW non_cooperating CPA 91.4 m at 663 s"
duration_s: 910
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 173.854066, speed_mps: 3.13}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.13}
    - {north_m: -4820.434068, east_m: 519.064818, speed_mps: 3.13}
vessels:
  - name: "CR_GW 1"
    length_m: 29.7
    width_m: 7.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1800.910022, east_m: -2225.461343, course_deg: 97.641553, speed_mps: 3.807786}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
