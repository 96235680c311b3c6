schema: pelorus.scenario/1
name: "cr_gw_265"
description: "generated CR_GW (seed 2002, index 265): CR_GW non_cooperating CPA 44.9 m at 755 s"
duration_s: 1000
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 252.974987, speed_mps: 5.01}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.01}
    - {north_m: -2052.45199, east_m: -6702.800969, speed_mps: 5.01}
vessels:
  - name: "CR_GW 1"
    length_m: 13.2
    width_m: 3.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2133.939072, east_m: -1509.989014, course_deg: 212.780288, speed_mps: 5.065046}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
