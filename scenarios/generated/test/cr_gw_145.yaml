schema: pelorus.scenario/1
name: "cr_gw_145"
description: "generated CR_GW (seed 2002, index 145): CR_GW non_cooperating CPA 82.4 m at 607 s"
duration_s: 850
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 341.859954, speed_mps: 5.08}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.08}
    - {north_m: 6003.985014, east_m: -1967.050572, speed_mps: 5.08}
vessels:
  - name: "CR_GW 1"
    length_m: 33.4
    width_m: 7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4578.089298, east_m: 1081.023187, course_deg: 232.541197, speed_mps: 4.400248}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
