schema: pelorus.scenario/1
name: "ho_024"
description: "generated HO (seed 1001, index 24): HO non_cooperating CPA 29.8 m at 735 s"
duration_s: 980
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 29.610265, speed_mps: 3.17}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.17}
    - {north_m: 4439.710831, east_m: 2523.158992, speed_mps: 3.17}
vessels:
  - name: "HO 1"
    length_m: 31.7
    width_m: 7.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3589.29179, east_m: 4022.435728, course_deg: 240.932646, speed_mps: 4.434117}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
