schema: pelorus.scenario/1
name: "cr_so_212"
description: "generated CR_SO (seed 2002, index 212): CR_SO non_cooperating CPA 1.5 m at 679 s"
duration_s: 920
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 280.855956, speed_mps: 6.6}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.6}
    - {north_m: 1520.284844, east_m: -7927.541737, speed_mps: 6.6}
vessels:
  - name: "CR_SO 1"
    length_m: 14.8
    width_m: 5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -433.28302, east_m: -3933.754977, course_deg: 339.902559, speed_mps: 2.005443}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
