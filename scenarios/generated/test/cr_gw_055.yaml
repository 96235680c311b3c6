schema: pelorus.scenario/1
name: "cr_gw_055"
description: "generated CR_GW (seed 2002, index 55): CR_GW non_cooperating CPA 1.8 m at 658 s"
duration_s: 900
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 147.29487, speed_mps: 5.03}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.03}
    - {north_m: -5492.225125, east_m: 3526.640353, speed_mps: 5.03}
vessels:
  - name: "CR_GW 1"
    length_m: 14
    width_m: 3.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -6073.824795, east_m: 630.102758, course_deg: 19.406199, speed_mps: 5.304209}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
