schema: pelorus.scenario/1
name: "cr_so_026"
description: "generated CR_SO (seed 2002, index 26): CR_SO non_cooperating CPA 112.9 m at 361 s"
duration_s: 610
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 324.151577, speed_mps: 6.86}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.86}
    - {north_m: 5013.046012, east_m: -3621.967261, speed_mps: 6.86}
vessels:
  - name: "CR_SO 1"
    length_m: 27.6
    width_m: 7.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -300.085186, east_m: -3373.374026, course_deg: 38.264032, speed_mps: 8.535449}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
