schema: pelorus.scenario/1
name: "cr_gw_113"
description: "generated CR_GW (seed 3003, index 113): CR_GW wrong_way CPA 254.1 m at 684 s"
duration_s: 930
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 138.644889, speed_mps: 3.64}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.64}
    - {north_m: -4042.287002, east_m: 3558.130806, speed_mps: 3.64}
vessels:
  - name: "CR_GW 1"
    length_m: 35.4
    width_m: 9.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4644.624224, east_m: 384.180379, course_deg: 28.538456, speed_mps: 4.635596}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
