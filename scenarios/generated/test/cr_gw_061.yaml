schema: pelorus.scenario/1
name: "cr_gw_061"
description: "generated CR_GW (seed 2002, index 61): CR_GW wrong_way CPA 250.8 m at 865 s"
duration_s: 1110
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 39.581345, speed_mps: 3.73}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.73}
    - {north_m: 4732.456594, east_m: 3912.433856, speed_mps: 3.73}
vessels:
  - name: "CR_GW 1"
    length_m: 30.8
    width_m: 8.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2999.790208, east_m: 5571.089074, course_deg: 257.839934, speed_mps: 4.009266}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
