schema: pelorus.scenario/1
name: "cr_gw_183"
description: "generated CR_GW (seed 3003, index 183): CR_GW non_cooperating CPA 236.5 m at 541 s"
duration_s: 790
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 168.658071, speed_mps: 7.55}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.55}
    - {north_m: -7808.961311, east_m: 1566.328027, speed_mps: 7.55}
vessels:
  - name: "CR_GW 1"
    length_m: 12.8
    width_m: 2.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5860.593027, east_m: -2094.877401, course_deg: 60.428632, speed_mps: 6.62726}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
