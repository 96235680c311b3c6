schema: pelorus.scenario/1
name: "ho_062"
description: "generated HO (seed 3003, index 62): HO wrong_way CPA 138.9 m at 419 s"
duration_s: 660
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 208.08128, speed_mps: 6.1}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.1}
    - {north_m: -5316.623546, east_m: -2836.580701, speed_mps: 6.1}
vessels:
  - name: "HO 1"
    length_m: 15.3
    width_m: 3.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4005.189225, east_m: -2561.609892, course_deg: 41.377509, speed_mps: 5.325041}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
