schema: pelorus.scenario/1
name: "cr_gw_199"
description: "generated CR_GW (seed 2002, index 199): CR_GW non_cooperating CPA 101 m at 458 s"
duration_s: 700
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 212.003523, speed_mps: 5.1}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.1}
    - {north_m: -4723.446384, east_m: -2951.940761, speed_mps: 5.1}
vessels:
  - name: "CR_GW 1"
    length_m: 15.2
    width_m: 4.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1511.598222, east_m: -2673.607626, course_deg: 105.473535, speed_mps: 3.133606}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
