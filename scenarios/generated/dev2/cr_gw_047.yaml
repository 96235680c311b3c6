schema: pelorus.scenario/1
name: "cr_gw_047"
description: "generated CR_GW (seed 3003, index 47): CR_GW non_cooperating CPA 198.3 m at 679 s"
duration_s: 920
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 221.419989, speed_mps: 4.11}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.11}
    - {north_m: -4335.208037, east_m: -3824.68884, speed_mps: 4.11}
vessels:
  - name: "CR_GW 1"
    length_m: 10.1
    width_m: 2.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2738.171561, east_m: -3227.649767, course_deg: 162.191823, speed_mps: 7.227855}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
