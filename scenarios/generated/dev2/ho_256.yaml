schema: pelorus.scenario/1
name: "ho_256"
description: "generated HO (seed 3003, index 256): HO non_cooperating CPA 204.8 m at 310 s"
duration_s: 550
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 336.457284, speed_mps: 6.33}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.33}
    - {north_m: 5025.233846, east_m: -2189.490134, speed_mps: 6.33}
vessels:
  - name: "HO 1"
    length_m: 24.8
    width_m: 5.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4228.415405, east_m: -928.400444, course_deg: 171.8019, speed_mps: 7.744261}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
