schema: pelorus.scenario/1
name: "ho_192"
description: "generated HO (seed 3003, index 192): HO non_cooperating CPA 8.7 m at 467 s"
duration_s: 710
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 173.089132, speed_mps: 4.75}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.75}
    - {north_m: -5333.4663, east_m: 646.446811, speed_mps: 4.75}
vessels:
  - name: "HO 1"
    length_m: 8.2
    width_m: 2.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4851.880644, east_m: -788.198762, course_deg: 21.877274, speed_mps: 6.114247}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
