schema: pelorus.scenario/1
name: "cr_gw_117"
description: "generated CR_GW (seed 3003, index 117): CR_GW non_cooperating CPA 125.1 m at 870 s"
duration_s: 1120
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 58.202931, speed_mps: 4.37}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.37}
    - {north_m: 3632.744302, east_m: 5859.686015, speed_mps: 4.37}
vessels:
  - name: "CR_GW 1"
    length_m: 26.8
    width_m: 7.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1432.801116, east_m: 2678.840067, course_deg: 8.527049, speed_mps: 3.862615}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
