schema: pelorus.scenario/1
name: "ho_090"
description: "generated HO (seed 1001, index 90): HO non_cooperating CPA 217.5 m at 391 s"
duration_s: 640
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 33.978401, speed_mps: 5.45}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.45}
    - {north_m: 4550.914761, east_m: 3067.135283, speed_mps: 5.45}
vessels:
  - name: "HO 1"
    length_m: 26.9
    width_m: 5.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2906.060299, east_m: 1861.921334, course_deg: 219.951589, speed_mps: 3.372426}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
