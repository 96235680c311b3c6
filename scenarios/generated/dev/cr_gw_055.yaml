schema: pelorus.scenario/1
name: "cr_gw_055"
description: "generated CR_GW (seed 1001, index 55): CR_GW non_cooperating CPA 20.9 m at 502 s"
duration_s: 750
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 224.199942, speed_mps: 3.12}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.12}
    - {north_m: -3111.395118, east_m: -3025.693378, speed_mps: 3.12}
vessels:
  - name: "CR_GW 1"
    length_m: 33.2
    width_m: 6.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1294.543002, east_m: -1724.350469, course_deg: 76.527585, speed_mps: 1.319313}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
