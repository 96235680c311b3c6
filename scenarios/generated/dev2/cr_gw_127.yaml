schema: pelorus.scenario/1
name: "cr_gw_127"
description: "generated CR_GW (seed 3003, index 127): CR_GW non_cooperating CPA 193.4 m at 729 s"
duration_s: 970
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 323.055656, speed_mps: 5.45}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.45}
    - {north_m: 5823.514552, east_m: -4379.470346, speed_mps: 5.45}
vessels:
  - name: "CR_GW 1"
    length_m: 14.3
    width_m: 3.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2119.386794, east_m: 2310.945256, course_deg: 284.054156, speed_mps: 6.81604}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
