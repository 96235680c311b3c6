schema: pelorus.scenario/1
name: "cr_gw_145"
description: "generated CR_GW (seed 3003, index 145): CR_GW non_cooperating CPA 94.9 m at 441 s"
duration_s: 690
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 215.198941, speed_mps: 6.27}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.27}
    - {north_m: -5169.571141, east_m: -3646.588256, speed_mps: 6.27}
vessels:
  - name: "CR_GW 1"
    length_m: 29.9
    width_m: 9.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -265.019295, east_m: -2091.857482, course_deg: 166.430849, speed_mps: 4.873465}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
