schema: pelorus.scenario/1
name: "ho_084"
description: "generated HO (seed 2002, index 84): HO non_cooperating CPA 104.2 m at 358 s"
duration_s: 600
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 225.858396, speed_mps: 6.59}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.59}
    - {north_m: -4146.56844, east_m: -4272.714146, speed_mps: 6.59}
vessels:
  - name: "HO 1"
    length_m: 18.7
    width_m: 4.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2350.609315, east_m: -4858.428208, course_deg: 79.211882, speed_mps: 9.109795}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
