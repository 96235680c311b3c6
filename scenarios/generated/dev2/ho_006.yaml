schema: pelorus.scenario/1
name: "ho_006"
description: "generated HO (seed 3003, index 6): HO non_cooperating CPA 31.7 m at 362 s"
duration_s: 610
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 61.598096, speed_mps: 3.74}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.74}
    - {north_m: 2036.46265, east_m: 3766.059723, speed_mps: 3.74}
vessels:
  - name: "HO 1"
    length_m: 16.1
    width_m: 3.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 872.20718, east_m: 2864.124683, course_deg: 263.288106, speed_mps: 4.681837}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
