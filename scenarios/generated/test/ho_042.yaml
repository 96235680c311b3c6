schema: pelorus.scenario/1
name: "ho_042"
description: "generated HO (seed 2002, index 42): HO non_cooperating CPA 207.4 m at 542 s"
duration_s: 790
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 219.188344, speed_mps: 6.05}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.05}
    - {north_m: -5254.607738, east_m: -4283.773777, speed_mps: 6.05}
vessels:
  - name: "HO 1"
    length_m: 22.4
    width_m: 6.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4536.3974, east_m: -5836.933315, course_deg: 64.833194, speed_mps: 7.917023}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
