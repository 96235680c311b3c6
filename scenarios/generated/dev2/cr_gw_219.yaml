schema: pelorus.scenario/1
name: "cr_gw_219"
description: "generated CR_GW (seed 3003, index 219): CR_GW non_cooperating CPA 128 m at 719 s"
duration_s: 960
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 21.707853, speed_mps: 6.08}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.08}
    - {north_m: 7281.028923, east_m: 2898.629341, speed_mps: 6.08}
vessels:
  - name: "CR_GW 1"
    length_m: 16.5
    width_m: 5.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3565.794882, east_m: 6062.20089, course_deg: 275.055124, speed_mps: 6.111965}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
