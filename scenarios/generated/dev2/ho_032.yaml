schema: pelorus.scenario/1
name: "ho_032"
description: "generated HO (seed 3003, index 32): HO wrong_way CPA 198.1 m at 457 s"
duration_s: 700
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 333.786197, speed_mps: 5.05}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.05}
    - {north_m: 4965.736226, east_m: -2444.931232, speed_mps: 5.05}
vessels:
  - name: "HO 1"
    length_m: 27.1
    width_m: 6.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2460.087118, east_m: -2007.527201, course_deg: 121.471102, speed_mps: 2.126242}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
