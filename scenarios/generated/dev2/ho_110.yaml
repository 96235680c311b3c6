schema: pelorus.scenario/1
name: "ho_110"
description: "generated HO (seed 3003, index 110): HO non_cooperating CPA 115.7 m at 540 s"
duration_s: 780
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 93.196748, speed_mps: 4.03}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.03}
    - {north_m: -286.820871, east_m: 5135.396513, speed_mps: 4.03}
vessels:
  - name: "HO 1"
    length_m: 7.1
    width_m: 1.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -130.004609, east_m: 2877.313079, course_deg: 280.10812, speed_mps: 1.307791}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
