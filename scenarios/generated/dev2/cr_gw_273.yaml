schema: pelorus.scenario/1
name: "cr_gw_273"
description: "generated CR_GW (seed 3003, index 273): CR_GW non_cooperating CPA 202.6 m at 335 s"
duration_s: 580
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 228.078701, speed_mps: 6.28}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.28}
    - {north_m: -3769.739337, east_m: -4198.302406, speed_mps: 6.28}
vessels:
  - name: "CR_GW 1"
    length_m: 28.6
    width_m: 6.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2082.57142, east_m: -3278.81211, course_deg: 151.304807, speed_mps: 11.269138}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
