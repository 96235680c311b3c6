schema: pelorus.scenario/1
name: "ho_288"
description: "generated HO (seed 3003, index 288): HO non_cooperating CPA 42.4 m at 558 s"
duration_s: 800
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 167.75224, speed_mps: 5.74}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.74}
    - {north_m: -6441.962141, east_m: 1398.423317, speed_mps: 5.74}
vessels:
  - name: "HO 1"
    length_m: 21.2
    width_m: 6.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -7037.089662, east_m: 804.708199, course_deg: 357.537573, speed_mps: 7.010069}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
