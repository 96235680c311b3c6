schema: pelorus.scenario/1
name: "cr_gw_237"
description: "generated CR_GW (seed 3003, index 237): CR_GW non_cooperating CPA 121.6 m at 705 s"
duration_s: 950
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 145.484855, speed_mps: 3.2}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.2}
    - {north_m: -4152.841252, east_m: 2855.785275, speed_mps: 3.2}
vessels:
  - name: "CR_GW 1"
    length_m: 14.3
    width_m: 3.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2407.271885, east_m: -433.492827, course_deg: 74.155313, speed_mps: 2.698141}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
