schema: pelorus.scenario/1
name: "ho_162"
description: "generated HO (seed 2002, index 162): HO wrong_way CPA 247.9 m at 680 s"
duration_s: 930
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 185.076768, speed_mps: 6.17}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.17}
    - {north_m: -7707.74365, east_m: -684.747717, speed_mps: 6.17}
vessels:
  - name: "HO 1"
    length_m: 35.6
    width_m: 8.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -6454.77093, east_m: 679.711769, course_deg: 340.668238, speed_mps: 3.569779}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
