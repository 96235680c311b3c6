schema: pelorus.scenario/1
name: "ho_238"
description: "generated HO (seed 3003, index 238): HO non_cooperating CPA 84.2 m at 446 s"
duration_s: 690
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 122.181538, speed_mps: 6.9}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.9}
    - {north_m: -3600.932804, east_m: 5722.27262, speed_mps: 6.9}
vessels:
  - name: "HO 1"
    length_m: 19.4
    width_m: 5.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2295.365833, east_m: 4481.377035, course_deg: 291.694404, speed_mps: 4.437906}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
