schema: pelorus.scenario/1
name: "ho_000"
description: "generated HO (seed 3003, index 0): HO non_cooperating CPA 265.3 m at 564 s"
duration_s: 810
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 228.032229, speed_mps: 3.79}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.79}
    - {north_m: -3390.30542, east_m: -3769.577585, speed_mps: 3.79}
vessels:
  - name: "HO 1"
    length_m: 35.1
    width_m: 8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2803.554131, east_m: -2770.492654, course_deg: 49.100067, speed_mps: 3.183806}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
