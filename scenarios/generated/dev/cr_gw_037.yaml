schema: pelorus.scenario/1
name: "cr_gw_037"
description: "generated CR_GW (seed 1001, index 37): CR_GW wrong_way CPA 200.1 m at 442 s"
duration_s: 690
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 77.762492, speed_mps: 6.94}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.94}
    - {north_m: 1438.942926, east_m: 6634.344973, speed_mps: 6.94}
vessels:
  - name: "CR_GW 1"
    length_m: 26.4
    width_m: 6.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3764.041971, east_m: 5296.956333, course_deg: 330.459583, speed_mps: 11.038081}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
