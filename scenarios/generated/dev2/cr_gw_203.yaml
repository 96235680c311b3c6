schema: pelorus.scenario/1
name: "cr_gw_203"
description: "generated CR_GW (seed 3003, index 203): CR_GW non_cooperating CPA 272.6 m at 785 s"
duration_s: 1030
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 180.394665, speed_mps: 7.79}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.79}
    - {north_m: -10023.462202, east_m: -69.044763, speed_mps: 7.79}
vessels:
  - name: "CR_GW 1"
    length_m: 19.9
    width_m: 4.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3267.466631, east_m: -5338.087529, course_deg: 119.649514, speed_mps: 7.951609}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
