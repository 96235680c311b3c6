schema: pelorus.scenario/1
name: "cr_gw_027"
description: "generated CR_GW (seed 3003, index 27): CR_GW non_cooperating CPA 260.7 m at 727 s"
duration_s: 970
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 168.822665, speed_mps: 3.53}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.53}
    - {north_m: -5321.215203, east_m: 1051.441665, speed_mps: 3.53}
vessels:
  - name: "CR_GW 1"
    length_m: 36.1
    width_m: 11.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3355.786907, east_m: -2814.115519, course_deg: 72.248977, speed_mps: 4.479984}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
