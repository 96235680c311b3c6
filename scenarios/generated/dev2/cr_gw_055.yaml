schema: pelorus.scenario/1
name: "cr_gw_055"
description: "generated CR_GW (seed 3003, index 55): CR_GW non_cooperating CPA 12 m at 861 s"
duration_s: 1110
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 168.697, speed_mps: 3.33}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.33}
    - {north_m: -5585.816827, east_m: 1116.460508, speed_mps: 3.33}
vessels:
  - name: "CR_GW 1"
    length_m: 9.5
    width_m: 3.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1991.728561, east_m: -3079.947027, course_deg: 102.79373, speed_mps: 4.347262}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
