schema: pelorus.scenario/1
name: "ho_210"
description: "generated HO (seed 2002, index 210): HO non_cooperating CPA 155.4 m at 718 s"
duration_s: 960
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 259.08661, speed_mps: 4.28}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.28}
    - {north_m: -1156.548079, east_m: -5998.319263, speed_mps: 4.28}
vessels:
  - name: "HO 1"
    length_m: 32.4
    width_m: 7.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3278.213214, east_m: -7053.754886, course_deg: 58.069237, speed_mps: 6.725014}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
