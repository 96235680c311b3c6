schema: pelorus.scenario/1
name: "cr_so_068"
description: "generated CR_SO (seed 1001, index 68): CR_SO non_cooperating CPA 38.2 m at 810 s"
duration_s: 1050
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 55.575553, speed_mps: 5.74}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.74}
    - {north_m: 4537.81575, east_m: 6621.250427, speed_mps: 5.74}
vessels:
  - name: "CR_SO 1"
    length_m: 20.4
    width_m: 5.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 7412.929719, east_m: -1481.640581, course_deg: 132.238529, speed_mps: 8.804121}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
