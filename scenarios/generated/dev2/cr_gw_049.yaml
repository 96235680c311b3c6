schema: pelorus.scenario/1
name: "cr_gw_049"
description: "generated CR_GW (seed 3003, index 49): CR_GW colregs CPA 112.3 m at 766 s"
duration_s: 1010
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 153.299237, speed_mps: 5.35}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.35}
    - {north_m: -6614.030754, east_m: 3326.621325, speed_mps: 5.35}
vessels:
  - name: "CR_GW 1"
    length_m: 8.7
    width_m: 2.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -6755.742163, east_m: -773.626881, course_deg: 38.864762, speed_mps: 5.208105}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
