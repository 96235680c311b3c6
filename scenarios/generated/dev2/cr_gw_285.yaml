schema: pelorus.scenario/1
name: "cr_gw_285"
description: "generated CR_GW (seed 3003, index 285): CR_GW non_cooperating CPA 13.8 m at 320 s"
duration_s: 560
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 291.422745, speed_mps: 6.7}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.7}
    - {north_m: 2100.897073, east_m: -5354.59947, speed_mps: 6.7}
vessels:
  - name: "CR_GW 1"
    length_m: 17.3
    width_m: 4.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1845.295795, east_m: -2418.901567, course_deg: 158.765701, speed_mps: 3.60631}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
