schema: pelorus.scenario/1
name: "cr_gw_159"
description: "generated CR_GW (seed 3003, index 159): CR_GW non_cooperating CPA 235.9 m at 416 s"
duration_s: 660
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 303.495261, speed_mps: 5.83}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.83}
    - {north_m: 3227.213758, east_m: -4876.664454, speed_mps: 5.83}
vessels:
  - name: "CR_GW 1"
    length_m: 26.5
    width_m: 5.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3879.520058, east_m: -1283.248424, course_deg: 200.342215, speed_mps: 6.680935}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
