schema: pelorus.scenario/1
name: "cr_gw_019"
description: "generated CR_GW (seed 2002, index 19): CR_GW non_cooperating CPA 187.7 m at 376 s"
duration_s: 620
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 54.541431, speed_mps: 7.05}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.05}
    - {north_m: 3695.906976, east_m: 5189.40388, speed_mps: 7.05}
vessels:
  - name: "CR_GW 1"
    length_m: 7.8
    width_m: 1.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 172.095449, east_m: 2835.723905, course_deg: 331.127228, speed_mps: 3.583138}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
