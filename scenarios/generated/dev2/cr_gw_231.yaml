schema: pelorus.scenario/1
name: "cr_gw_231"
description: "generated CR_GW (seed 3003, index 231): CR_GW non_cooperating CPA 204.9 m at 308 s"
duration_s: 550
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 209.282423, speed_mps: 6.39}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.39}
    - {north_m: -4809.853655, east_m: -2697.224141, speed_mps: 6.39}
vessels:
  - name: "CR_GW 1"
    length_m: 32.1
    width_m: 9.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2473.729725, east_m: -1997.663305, course_deg: 62.408654, speed_mps: 4.352834}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
