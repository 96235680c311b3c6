schema: pelorus.scenario/1
name: "cr_so_104"
description: "generated CR_SO (seed 1001, index 104): CR_SO wrong_way CPA 196.6 m at 859 s"
duration_s: 1100
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 215.559748, speed_mps: 7.35}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.35}
    - {north_m: -8204.243509, east_m: -5864.947864, speed_mps: 7.35}
vessels:
  - name: "CR_SO 1"
    length_m: 14.4
    width_m: 3.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3404.238147, east_m: 4941.678847, course_deg: 259.517996, speed_mps: 10.06147}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
