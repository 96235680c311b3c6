schema: pelorus.scenario/1
name: "ho_172"
description: "generated HO (seed 3003, index 172): HO non_cooperating CPA 12.6 m at 682 s"
duration_s: 930
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 220.091342, speed_mps: 4.02}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.02}
    - {north_m: -4390.136493, east_m: -3695.704471, speed_mps: 4.02}
vessels:
  - name: "HO 1"
    length_m: 14.2
    width_m: 3.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2667.254563, east_m: -2781.75759, course_deg: 60.088796, speed_mps: 1.70653}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
