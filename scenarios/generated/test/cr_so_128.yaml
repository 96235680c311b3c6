schema: pelorus.scenario/1
name: "cr_so_128"
description: "generated CR_SO (seed 2002, index 128): CR_SO non_cooperating CPA 178.3 m at 510 s"
duration_s: 760
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 232.261535, speed_mps: 5.31}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.31}
    - {north_m: -3694.137778, east_m: -4773.029797, speed_mps: 5.31}
vessels:
  - name: "CR_SO 1"
    length_m: 24.7
    width_m: 7.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5057.086134, east_m: -1537.548346, course_deg: 347.286781, speed_mps: 6.921666}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
