schema: pelorus.scenario/1
name: "ho_060"
description: "generated HO (seed 3003, index 60): HO non_cooperating CPA 85.2 m at 549 s"
duration_s: 790
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 183.750698, speed_mps: 7.64}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.64}
    - {north_m: -8018.388756, east_m: -525.651138, speed_mps: 7.64}
vessels:
  - name: "HO 1"
    length_m: 28.9
    width_m: 7.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -6431.955133, east_m: -1909.875482, course_deg: 34.405835, speed_mps: 5.005659}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
