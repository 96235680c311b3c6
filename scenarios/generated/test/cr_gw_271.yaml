schema: pelorus.scenario/1
name: "cr_gw_271"
description: "generated CR_GW (seed 2002, index 271): CR_GW non_cooperating CPA 166.2 m at 639 s"
duration_s: 880
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 350.618097, speed_mps: 4.94}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.94}
    - {north_m: 6262.297951, east_m: -1034.684595, speed_mps: 4.94}
vessels:
  - name: "CR_GW 1"
    length_m: 20.3
    width_m: 6.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3753.036902, east_m: 724.291378, course_deg: 246.892953, speed_mps: 2.381836}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
