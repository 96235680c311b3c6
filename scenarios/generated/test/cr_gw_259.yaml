schema: pelorus.scenario/1
name: "cr_gw_259"
description: "generated CR_GW (seed 2002, index 259): CR_GW non_cooperating CPA 16.5 m at 495 s"
duration_s: 740
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 223.467525, speed_mps: 6.3}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.3}
    - {north_m: -4835.042526, east_m: -4583.078416, speed_mps: 6.3}
vessels:
  - name: "CR_GW 1"
    length_m: 34.4
    width_m: 11.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 802.368353, east_m: -2785.862108, course_deg: 168.305356, speed_mps: 6.358467}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
